// sun: the lecture's directional-light fragment shader (shaders/directional.frag), renamed
// for this example suite. Diffuse and an ungated Blinn highlight, clamped to 1.
#version 330 core

uniform vec3 Ambient;

uniform vec3 LightColor;

uniform vec3 LightDirection; // direction toward the light

uniform vec3 HalfVector;     // surface orientation for shiniest spots

uniform float Shininess;     // exponent for sharpening highlights

uniform float Strength;      // extra factor to adjust shininess

in vec4 Color;

in vec3 Normal;      // surface normal, interpolated between vertices

out vec4 FragColor;

void main() {

    // compute cosine of the directions, using dot products,

    float diffuse = max(0.0, dot(Normal, LightDirection));

    float specular = max(0.0, dot(Normal, HalfVector));

    specular = pow(specular, Shininess);  // sharpen the highlight

    vec3 scatteredLight = Ambient + LightColor * diffuse;

    vec3 reflectedLight = LightColor * specular * Strength;

    vec3 rgb = min(Color.rgb * scatteredLight + reflectedLight, vec3(1.0));

    FragColor = vec4(rgb, Color.a);

}
