// SPDX-License-Identifier: MIT
// The deformed region's surface (core/raycast/deformedregionfaces.h, texture space) projected with the ray
// caster's own camera (RayFrame, raycast_ray.glsl): a point p lies on the ray of ndc (x, y) when
// inverse(mat3(right, up, forward)) * (p - eye) is (x, y, 1) * depth (perspective) or (x, y, depth) (orthographic).
// So each face covers exactly the pixels whose ray crosses it. Perspective clips at a depth of 1e-4 (the eye may be
// inside the region: its rays still cross a face on the way out); orthographic keeps every face, which only covers
// more. No depth test: the stencil only asks whether any face covers a pixel.
#version 330 core

layout(location = 0) in vec3 a_position;

uniform vec3 u_eye;
uniform mat3 u_toFrame;
uniform bool u_ortho;

void main()
{
    vec3 a = u_toFrame * (a_position - u_eye);
    gl_Position = u_ortho ? vec4(a.xy, 0.0, 1.0) : vec4(a.xy, a.z - 2e-4, a.z);
}
