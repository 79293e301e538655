// Shading models slide: colour only, with the ambient shader's interface; the colour is
// declared flat (one colour per triangle, from its provoking vertex).
#version 330 core

uniform mat4 MVPMatrix;

in vec4 VertexColor;

in vec4 VertexPosition;

flat out vec4 Color;

void main()

{

    Color = VertexColor;

    gl_Position = MVPMatrix * VertexPosition;

}
