#version 330 core

// The colour attribute and the eye-space position, for a fog by distance from the eye.

uniform mat4 MVPMatrix;
uniform mat4 MVMatrix;

in vec4 VertexColor;
in vec4 VertexPosition;

out vec4 Color;
out vec4 EyePosition;

void main() {
    Color = VertexColor;
    EyePosition = MVMatrix * VertexPosition;
    gl_Position = MVPMatrix * VertexPosition;
}
