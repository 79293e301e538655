// Fixed (lecture defect 2): the light vector is measured from the eye-space vertex position.
// Vertex shader pulling point-light calculations up from the fragment shader.

#version 330 core

uniform mat4 MVPMatrix;

uniform mat4 MVMatrix;       // fixed: the vertex position is needed in eye space

uniform mat3 NormalMatrix;

uniform vec3 LightPosition;    // consume in the vertex shader now

uniform vec3 EyeDirection;

uniform float ConstantAttenuation;

uniform float LinearAttenuation;

uniform float QuadraticAttenuation;

in vec4 VertexColor;

in vec3 VertexNormal;

in vec4 VertexPosition;

out vec4 Color;

out vec3 Normal;

out vec3 LightDirection;    // send the results instead

out vec3 HalfVector;

out float Attenuation;

void main() {

    Color = VertexColor;

    Normal = normalize(NormalMatrix * VertexNormal);

    // Compute these in the vertex shader instead of the fragment shader

    LightDirection = LightPosition - vec3(MVMatrix * VertexPosition);

    float lightDistance = length(LightDirection);

    LightDirection = LightDirection / lightDistance;

    Attenuation = 1.0 /

                (ConstantAttenuation +

                   LinearAttenuation * lightDistance +

                QuadraticAttenuation * lightDistance * lightDistance);

    HalfVector = normalize(LightDirection + EyeDirection);

    gl_Position = MVPMatrix * VertexPosition;

}
