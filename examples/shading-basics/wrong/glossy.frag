// A deliberately wrong glossy.frag (README.md): the student forgot that the interpolated light
// vector is not of unit length. L is the unnormalised vector to the light, so N.L grows with the
// light's distance and every lit pixel is too bright. Every glossy case catches it.
#version 420 core

// Output

layout (location = 0) out vec4 color;

// Input from vertex shader

in VS_OUT

{

    vec3 N;

    vec3 L;

    vec3 V;

} fs_in;

// Material properties

uniform vec3 diffuse_albedo = vec3(0.5, 0.2, 0.7);

uniform vec3 specular_albedo = vec3(0.7);

uniform float specular_power = 128.0;

void main(void)

{

    // Normalize the incoming N, L, and V vectors

    vec3 N = normalize(fs_in.N);

    vec3 L = fs_in.L;  // the mistake: normalize() dropped

    vec3 V = normalize(fs_in.V);

    // Calculate R locally

    vec3 R = reflect(-L, N);

    // Compute the diffuse and specular components for each

    // fragment

    vec3 diffuse = max(dot(N, L), 0.0) * diffuse_albedo;

    vec3 specular = pow(max(dot(R, V), 0.0), specular_power) *

                    specular_albedo;

    // Write final color to the framebuffer

    color = vec4(diffuse + specular, 1.0);

}
