// SPDX-License-Identifier: MIT
// The ray-casting skeleton. ShaderProgram puts the feature #defines (BLEND_*, SHADING, DEFORM,
// INVERSE_ITERATIONS, NEIGHBOURS, SKIPPING, JITTER, CLIP_PLANE) after #version and expands the #include lines. Each part
// fills one extension point; core/raycast/cpuraycaster.cpp computes the same function on the CPU.
//
// Samples sit at t0 + k * step along the ray, so empty-space skipping only ever drops samples, never moves
// them: images with skipping on and off agree.
#version 330 core

#include "raycast_uniforms.glsl"
#include "raycast_ray.glsl"
#include "raycast_sample.glsl"
#include "raycast_shade.glsl"
#include "raycast_skip.glsl"
#include "raycast_blend.glsl"

out vec4 fragColor;

void main()
{
    Ray ray = pixelRay(gl_FragCoord.xy);
    float tNear;
    float tFar;
    if (!raySpan(ray, tNear, tFar)) {
        fragColor = vec4(u_background, 1.0);
        return;
    }
    float t0 = tNear + rayJitter(gl_FragCoord.xy) * u_step;
    int kEnd = int(floor((tFar - t0) / u_step));

    SkipState skip = skipBegin(ray);
    BlendState state = blendBegin();
    for (int k = 0; k <= kEnd; ++k) {
        vec3 y = ray.origin + ray.dir * (t0 + float(k) * u_step);
        skipEmpty(skip, ray, t0, kEnd, k, y);
        float valid = float(k <= kEnd);
        if (blendStep(state, ray, t0 + float(k) * u_step, y, valid))
            break;
    }
    fragColor = vec4(blendEnd(state, ray), 1.0);
}
