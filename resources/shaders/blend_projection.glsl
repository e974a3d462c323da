// SPDX-License-Identifier: MIT
// Maximum, minimum or average intensity projection of the value, classified once at the end.
//
// Skipping (render/occupancytexture.h) leaves out only samples that cannot change the pixel:
// - MIP: bricks whose bound (the largest value any of their samples can take, a little above the brick's
//   maximum) does not exceed the ray's maximum so far, the bricks the table shows as empty however high the ray
//   goes (the occupancy's distance), and everything after the ray has met the volume's largest value.
// - MinIP: the mirror.
// - Average: every sample is in the denominator, so nothing may be dropped; a brick of one constant value
//   (distance 1 in the occupancy, its quantised value q as the bound) is added as n samples of q in one step. The
//   sum is an integer in 2^-16 units of the TF coordinate (CpuRayCaster does the same), so n * q is the very sum n
//   additions give.

struct BlendState
{
    float m;
    float count;
    float extreme; // MIP/MinIP: the ray may stop once m reaches it
    uint sumLo; // average: the sum of the quantised values, in two 32-bit words
    uint sumHi;
};

BlendState blendBegin()
{
    float extreme = 1e30;
#if defined(SKIPPING) && (defined(BLEND_MIP) || defined(BLEND_MINIP))
    // As volumeValue() computes it, from the same texel: no sample can lie beyond it.
    extreme = texelFetch(u_volume, u_extremeVoxel, 0).r * u_valueScale + u_valueOffset;
#endif
#if defined(BLEND_MIP)
    return BlendState(-1e30, 0.0, extreme, 0u, 0u);
#elif defined(BLEND_MINIP)
#ifndef SKIPPING
    extreme = -1e30;
#endif
    return BlendState(1e30, 0.0, extreme, 0u, 0u);
#else
    return BlendState(0.0, 0.0, extreme, 0u, 0u);
#endif
}

#if defined(BLEND_AVERAGE)
void addQuantised(inout BlendState s, float v, uint n)
{
    uint add = uint(clamp(v, 0.0, 1.0) * 65536.0 + 0.5) * n; // below 2^32: n < 2^16 (skipEmpty)
    s.sumLo += add;
    s.sumHi += s.sumLo < add ? 1u : 0u;
}
#endif

bool blendStep(inout BlendState s, Ray ray, float t, vec3 y, float valid, int iterations)
{
    vec3 x;
    float inside;
    float v = sampleValue(y, iterations, x, inside);
    bool use = inside * valid > 0.0;
#if defined(BLEND_MIP)
    s.m = use ? max(s.m, v) : s.m;
    s.count += use ? 1.0 : 0.0;
    return s.m >= s.extreme;
#elif defined(BLEND_MINIP)
    s.m = use ? min(s.m, v) : s.m;
    s.count += use ? 1.0 : 0.0;
    return s.m <= s.extreme;
#else
    addQuantised(s, v, use ? 1u : 0u);
    s.count += use ? 1.0 : 0.0;
    return false;
#endif
}

// Whether the ray's state lets it skip at all, and how many samples before the first one past the skipped bricks a
// skip lands (blend_iso.glsl needs the last of them): any state, none.
float blendMaySkip(BlendState s)
{
    return 1.0;
}

const float BLEND_SKIP_LANDS_BEFORE = 0.0;

float blendSkipsBrick(BlendState s, float bound)
{
#if defined(BLEND_MIP)
    return bound <= s.m ? 1.0 : 0.0;
#elif defined(BLEND_MINIP)
    return bound >= s.m ? 1.0 : 0.0;
#else
    return 0.0;
#endif
}

// bound: the average's constant brick's quantised value (render/occupancytexture.h).
void blendSkipped(inout BlendState s, float bound, float samples)
{
#if defined(BLEND_AVERAGE) && defined(SKIPPING)
    // Only undeformed (the renderer's choice), so every sample is inside.
    uint add = uint(bound) * uint(samples); // below 2^32: samples < 2^16 (skipEmpty)
    s.sumLo += add;
    s.sumHi += s.sumLo < add ? 1u : 0u;
    s.count += samples;
#endif
}

vec3 blendEnd(BlendState s, Ray ray)
{
    if (s.count == 0.0)
        return u_background;
#if defined(BLEND_AVERAGE)
    s.m = (float(s.sumHi) * 4294967296.0 + float(s.sumLo)) / (65536.0 * s.count);
#endif
    vec4 c = textureLod(u_tf, s.m, 0.0);
    return c.rgb * c.a + (1.0 - c.a) * u_background;
}
