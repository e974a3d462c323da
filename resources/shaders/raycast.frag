// SPDX-License-Identifier: MIT
// The ray-casting skeleton. ShaderProgram puts the feature #defines (BLEND_*, SHADING, DEFORM,
// INVERSE_ITERATIONS, NEIGHBOURS, SKIPPING, JITTER, CLIP_PLANE) after #version and expands the #include lines. Each part
// fills one extension point; core/raycast/cpuraycaster.cpp computes the same function on the CPU.
//
// Samples sit at t0 + k * step along the ray, so empty-space skipping only ever drops samples, never moves
// them: images with skipping on and off agree.
//
// Deformed: only samples inside the bounds of the deformed cells (u_deformMin/Max, DeformedCells) take the
// inverse iterations; before and after that stretch of the ray the same samples are taken with iterations = 0,
// which is exact there. Three loops over one running k rather than a branch per sample: llvmpipe runs both
// sides of a branch, but leaves a loop as soon as no pixel of its block is still in it.
#version 330 core

#include "raycast_uniforms.glsl"
#include "raycast_ray.glsl"
#include "raycast_sample.glsl"
#include "raycast_shade.glsl"
#include "raycast_skip.glsl"
#include "raycast_blend.glsl"

out vec4 fragColor;

#ifdef DEFORM
uniform vec3 u_deformMin;
uniform vec3 u_deformMax;

// The samples [kA, kB] whose positions may lie in the deformed cells' bounds (one sample of margin each side).
void deformedSamples(Ray ray, float t0, int kEnd, out int kA, out int kB)
{
    vec3 inv = (step(0.0, ray.dir) * 2.0 - 1.0) / max(abs(ray.dir), vec3(1e-20));
    vec3 ta = (u_deformMin - ray.origin) * inv;
    vec3 tb = (u_deformMax - ray.origin) * inv;
    vec3 lo = min(ta, tb);
    vec3 hi = max(ta, tb);
    float tIn = max(max(lo.x, lo.y), lo.z);
    float tOut = min(min(hi.x, hi.y), hi.z);
    float a = clamp(floor((tIn - t0) / u_step) - 1.0, 0.0, float(kEnd + 1));
    float b = clamp(ceil((tOut - t0) / u_step) + 1.0, -1.0, float(kEnd));
    kA = int(a);
    kB = tIn <= tOut ? int(b) : -1;
}
#endif

// Samples k .. kLimit - 1 with `iterations` (a literal at every call) inverse iterations; sets done when the
// ray is finished. A skip may land at or past kLimit: that sample is left to the next loop.
void march(inout BlendState state, inout bool done, inout int k, SkipState skip, Ray ray, float t0, int kEnd, int kLimit, int iterations)
{
    while (!done && k < kLimit) {
        vec3 y = ray.origin + ray.dir * (t0 + float(k) * u_step);
        skipEmpty(skip, ray, t0, kEnd, k, y);
        float valid = float(k < kLimit);
        done = blendStep(state, ray, t0 + float(k) * u_step, y, valid, iterations);
        k += int(valid);
    }
}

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
    bool done = false;
    int k = 0;
#ifdef DEFORM
    int kA;
    int kB;
    deformedSamples(ray, t0, kEnd, kA, kB);
    if (kB < kA) { // misses the deformation: one plain loop
        kA = kEnd + 1;
        kB = kEnd;
    }
    march(state, done, k, skip, ray, t0, kEnd, kA, 0);
    march(state, done, k, skip, ray, t0, kEnd, kB + 1, INVERSE_ITERATIONS);
#endif
    march(state, done, k, skip, ray, t0, kEnd, kEnd + 1, 0);
    fragColor = vec4(blendEnd(state, ray), 1.0);
}
