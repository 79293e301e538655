#version 330 core

uniform mat4 MVPMatrix;

uniform mat4 MVMatrix;     // now need the transform, minus perspective

uniform mat3 NormalMatrix;

in vec4 VertexColor;

in vec3 VertexNormal;

in vec4 VertexPosition;

out vec4 Color;

out vec3 Normal;

out vec4 Position;   // adding position, so we know where we are

void main()

{

    Color = VertexColor;

    Normal = NormalMatrix * VertexNormal;  // normalised in the fragment stage instead

    Position = MVMatrix * VertexPosition;     // pre-perspective space

    gl_Position = MVPMatrix * VertexPosition; // includes perspective

}
