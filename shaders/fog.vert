#version 330 core

uniform mat4 VP;

in vec4 vColor;

in vec4 vPos;

out vec4 Color;

out vec4 ptloc;

void main()

{

    Color = vColor;

    ptloc = VP * vPos;

    gl_Position = ptloc;

}
