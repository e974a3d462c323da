// SPDX-License-Identifier: MIT
// The ray-casting skeleton. ShaderProgram puts the feature #defines (BLEND_*, SHADING, DEFORM,
// INVERSE_ITERATIONS, NEIGHBOURS, SKIPPING, JITTER, CLIP_PLANE, DEFORM_OUTSIDE) after #version and expands the #include lines. Each part
// fills one extension point; core/raycast/cpuraycaster.cpp computes the same function on the CPU.
//
// Samples sit at t0 + k * step along the ray, so empty-space skipping only ever drops samples, never moves
// them: images with skipping on and off agree. What each blend mode may drop is its own (blendSkipsBrick,
// blendSkipped in the blend parts), so skipping comes after the blend part.
//
// Deformed: only the samples between a ray's first and last point in a deformed cell (CellMarks for the shading
// in use, marched on their distance texture within the cells' bounds u_deformMin/Max) take the inverse
// iterations; before and after that stretch of the ray the same samples are taken with iterations = 0, which is
// exact there. Three loops over one running k rather than a branch per sample: llvmpipe runs both sides of a
// branch, but leaves a loop as soon as no pixel of its block is still in it (README.md, "Measured", has the costs).
// DEFORM_OUTSIDE (render/deformsplitpass.h): the pixels whose ray crosses no deformed cell, where one plain loop
// is exact; the renderer's stencil keeps them apart from the others, so they skip the search and the split loops.
#version 330 core

#include "raycast_uniforms.glsl"
#include "raycast_ray.glsl"
#include "raycast_sample.glsl"
#include "raycast_shade.glsl"
#include "raycast_blend.glsl"
#include "raycast_skip.glsl"

out vec4 fragColor;

#ifdef DEFORM
uniform vec3 u_deformMin;
uniform vec3 u_deformMax;
uniform sampler3D u_cellDistance; // R8 on the march grid (CellMarks): Chebyshev distance to the nearest deformed block
uniform vec3 u_marchScale;        // texture -> march-grid coordinates (cells per axis / cells per block)
uniform vec3 u_marchTexScale;     // march-grid coordinates -> its texture's (1 / blocks per axis)

// From tA towards tLimit (dirSign +1: forward, -1: backward), the first point of the ray in a block of cells
// with a deformed one: found = true there. Each step leaves the cube of undeformed blocks around the current one
// (its distance - 1), so every point between tA and the result is undeformed, also where the march gives up
// (32 steps) or passes tLimit (found = false). Lookups outside the box clamp to the edge blocks, as the field
// clamps to its edge nodes.
float marchToDeformed(Ray ray, float tA, float tLimit, float dirSign, out bool found)
{
    vec3 d = ray.dir * u_marchScale * dirSign; // blocks per mm along the march
    vec3 sgn = step(0.0, d);
    vec3 inv = (sgn * 2.0 - 1.0) / max(abs(d), vec3(1e-20));
    float left = abs(tLimit - tA);
    float s = 0.0;
    int i = 0;
    found = false;
    bool more = true;
    while (more) {
        vec3 q = (ray.origin + ray.dir * (tA + dirSign * s)) * u_marchScale;
        float dist = floor(textureLod(u_cellDistance, q * u_marchTexScale, 0.0).r * 255.0 + 0.5);
        vec3 bound = floor(q) + mix(vec3(1.0 - dist), vec3(dist), sgn);
        vec3 tq = (bound - q) * inv;
        found = dist < 0.5;
        float next = s + max(min(min(tq.x, tq.y), tq.z), 0.0) + 1e-3 * u_step;
        more = !found && next <= left && ++i < 32;
        s = found ? s : min(next, left + u_step);
    }
    return tA + dirSign * s;
}

// The samples [kA, kB] that may need the inverse iterations (one sample of margin each side): those between the
// ray's first and last point in a deformed cell, searched within the deformed cells' bounds.
void deformedSamples(Ray ray, float t0, int kEnd, out int kA, out int kB)
{
    vec3 inv = (step(0.0, ray.dir) * 2.0 - 1.0) / max(abs(ray.dir), vec3(1e-20));
    vec3 ta = (u_deformMin - ray.origin) * inv;
    vec3 tb = (u_deformMax - ray.origin) * inv;
    vec3 lo = min(ta, tb);
    vec3 hi = max(ta, tb);
    float tIn = max(max(max(lo.x, lo.y), lo.z), t0 - u_step);
    float tOut = min(min(min(hi.x, hi.y), hi.z), t0 + float(kEnd + 1) * u_step);
    bool hit = tIn <= tOut;
    bool found;
    tIn = marchToDeformed(ray, tIn, tOut, 1.0, found);
    hit = hit && tIn <= tOut;
    bool foundOut;
    float back = marchToDeformed(ray, tOut, tIn, -1.0, foundOut);
    tOut = found ? max(back, tIn) : back; // a corner clipped within the step's margin still counts
    hit = hit && tIn <= tOut;
    float a = clamp(floor((tIn - t0) / u_step) - 1.0, 0.0, float(kEnd + 1));
    float b = clamp(ceil((tOut - t0) / u_step) + 1.0, -1.0, float(kEnd));
    kA = int(a);
    kB = hit ? int(b) : -1;
}
#endif

// Samples k .. kLimit - 1 with `iterations` (a literal at every call) inverse iterations; sets done when the
// ray is finished. A skip may land at or past kLimit: that sample is left to the next loop.
void march(inout BlendState state, inout bool done, inout int k, SkipState skip, Ray ray, float t0, int kEnd, int kLimit, int iterations)
{
    while (!done && k < kLimit) {
        vec3 y = ray.origin + ray.dir * (t0 + float(k) * u_step);
        skipEmpty(skip, ray, t0, kEnd, k, y, state);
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
#if defined(DEFORM) && !defined(DEFORM_OUTSIDE)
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
