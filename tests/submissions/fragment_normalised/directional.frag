// The slide elides this header ("..."); completed with the uniforms the body uses, declared
// as the lecture's point-light fragment shader (vertex stage) declares them.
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
    vec3 normal = normalize(Normal);  // the interpolated normal, normalised here only

    // compute cosine of the directions, using dot products,

    float diffuse = max(0.0, dot(normal, LightDirection));

    float specular = max(0.0, dot(normal, HalfVector));

    specular = pow(specular, Shininess);  // sharpen the highlight

    vec3 scatteredLight = Ambient + LightColor * diffuse;

    vec3 reflectedLight = LightColor * specular * Strength;

    vec3 rgb = min(Color.rgb * scatteredLight + reflectedLight, vec3(1.0));

    FragColor = vec4(rgb, Color.a);

}
