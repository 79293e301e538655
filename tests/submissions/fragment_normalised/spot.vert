// Vertex shader for spotlight computed in the fragment shader

#version 330 core

uniform mat4 MVPMatrix;

uniform mat4 MVMatrix;

uniform mat3 NormalMatrix;

in vec4 VertexColor;

in vec3 VertexNormal;

in vec4 VertexPosition;

out vec4 Color;

out vec3 Normal;

out vec4 Position;

void main()

{

    Color = VertexColor;

    Normal = NormalMatrix * VertexNormal;  // normalised in the fragment stage instead

    Position = MVMatrix * VertexPosition;

    gl_Position = MVPMatrix * VertexPosition;

}
