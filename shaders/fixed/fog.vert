// Fixed (lecture defect 5): the fog's distance and height come from the eye-space position and
// the world-space height, not from clip space.
#version 330 core

uniform mat4 VP;

uniform mat4 MV;  // fixed: object to eye space

uniform mat4 M;   // fixed: object to world space

in vec4 vColor;

in vec4 vPos;

out vec4 Color;

out vec3 eyePos;

out float worldHeight;

void main()

{

    Color = vColor;

    eyePos = vec3(MV * vPos);

    worldHeight = (M * vPos).y;

    gl_Position = VP * vPos;

}
