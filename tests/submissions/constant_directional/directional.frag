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
    FragColor = vec4(1.0, 0.0, 1.0, 1.0);  // magenta, whatever the light
}
