// Fixed (lecture defect 5): distance from the eye-space position, height in world space.
#version 330 core

uniform int enable_fog = 1;

uniform vec4 fog_color = vec4(0.7, 0.8, 0.9, 0.0);

in vec4 Color;

in vec3 eyePos;

in float worldHeight;

out vec4 FragColor;

vec4 fog(vec4 c) {

    float z = length(eyePos);

    float de = 25 * smoothstep(0.0, 6.0, 1.0 - worldHeight);

    float di = 45 * smoothstep(0.0, 4.0, 2.0 - worldHeight);

    float extinction   = exp(-z * de);

    float inscattering = exp(-z * di);

    return c * extinction + fog_color * (1.0 - inscattering);

}

void main(void) {

    if (enable_fog == 1)

        FragColor = fog(Color);

    else 

        FragColor = Color;

}
