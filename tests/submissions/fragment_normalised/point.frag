// The slide elides the first uniforms ("..."); completed with the declarations of the
// directional fragment shader, plus the light's position. "... shading as before ..." is
// completed with the diffuse, specular-gate and attenuation lines of the lecture's later
// point-light slide (point light in the vertex shader, its fragment shader).
#version 330 core

uniform vec3 Ambient;

uniform vec3 LightColor;

uniform vec3 LightPosition;  // location of the light, eye space

uniform float Shininess;

uniform float Strength;

uniform vec3 EyeDirection;

uniform float ConstantAttenuation; // attenuation coefficients

uniform float LinearAttenuation;

uniform float QuadraticAttenuation;

in vec4 Color;

in vec3 Normal;

in vec4 Position;

out vec4 FragColor;

void main() {
    vec3 normal = normalize(Normal);  // the interpolated normal, normalised here only

    // find the direction and distance of the light, which changes fragment to fragment for a local light

    vec3 lightDirection = LightPosition - vec3(Position);

    float lightDistance = length(lightDirection);

    // normalize the light direction vector, so that a dot products give cosines

    lightDirection = lightDirection / lightDistance;

    // model how much light is available for this fragment

    float attenuation = 1.0 /

                (ConstantAttenuation +

                   LinearAttenuation * lightDistance +

                QuadraticAttenuation * lightDistance * lightDistance);

    // the direction of maximum highlight also changes per fragment

    vec3 halfVector = normalize(lightDirection + EyeDirection);

    float diffuse = max(0.0, dot(normal, lightDirection));

    float specular = max(0.0, dot(normal, halfVector));

    if (diffuse == 0.0)

        specular = 0.0;

    else

        specular = pow(specular, Shininess) * Strength;

    vec3 scatteredLight = Ambient + LightColor * diffuse * attenuation;

    vec3 reflectedLight = LightColor * specular * attenuation;

    vec3 rgb = min(Color.rgb * scatteredLight + reflectedLight,

                   vec3(1.0));

    FragColor = vec4(rgb, Color.a);

}
