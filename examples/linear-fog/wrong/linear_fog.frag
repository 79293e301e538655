#version 330 core

// Classic linear fog: the colour kept in full up to FogStart from the eye, fading linearly to
// FogColor at FogEnd (OpenGL's fixed-function GL_LINEAR fog, on the eye distance).

uniform vec4 FogColor = vec4(0.6, 0.65, 0.7, 1.0);
uniform float FogStart = 2.5;
uniform float FogEnd = 4.5;

in vec4 Color;
in vec4 EyePosition;

out vec4 FragColor;

void main() {
    float z = length(EyePosition.xyz);
    // Wrong: the fog factor not clamped, so the colour is extrapolated nearer than FogStart.
    float f = (FogEnd - z) / (FogEnd - FogStart);
    FragColor = vec4(mix(FogColor.rgb, Color.rgb, f), Color.a);
}
