// A toon (cel) shader: the lecture's directional light with its diffuse term cut into four bands
// and a hard-edged highlight. No reference model computes this formula, so its cases are golden
// (docs/cases.md#golden-images): they check that it draws as it did when recorded.
#version 330 core

uniform vec3 Ambient;
uniform vec3 LightColor;
uniform vec3 LightDirection;  // toward the light, eye space
uniform vec3 HalfVector;

in vec4 Color;
in vec3 Normal;

out vec4 FragColor;

void main() {
    vec3 normal = normalize(Normal);
    float diffuse = max(0.0, dot(normal, LightDirection));
    float band = floor(diffuse * 3.0) / 3.0;               // an edit: three bands, not four
    float highlight = step(0.97, max(0.0, dot(normal, HalfVector)));
    vec3 rgb = Color.rgb * (Ambient + LightColor * band) + LightColor * highlight * 0.5;
    FragColor = vec4(min(rgb, vec3(1.0)), Color.a);
}
