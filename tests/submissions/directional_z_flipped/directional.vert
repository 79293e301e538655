#version 330 core

uniform mat4 MVPMatrix;

uniform mat3 NormalMatrix; // to transform normals

in vec4 VertexColor;

in vec3 VertexNormal;      // we now need a surface normal

in vec4 VertexPosition;

out vec4 Color;

out vec3 Normal;         // interpolate the normalized normal

void main()

{

    Color = VertexColor;

    // transform the normal, without perspective, and normalize it

    Normal = normalize(NormalMatrix * VertexNormal);

    gl_Position = MVPMatrix * VertexPosition;
    gl_Position.z = -gl_Position.z;

}
