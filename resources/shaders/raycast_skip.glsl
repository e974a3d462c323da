// SPDX-License-Identifier: MIT
// Extension point "skip": jump over bricks the TF-aware occupancy marks empty (dilated by the largest
// displacement when deformed). The texture holds each brick's Chebyshev distance D to the nearest visible
// brick, so the ray leaves the whole empty cube of radius D-1 around its brick in one step. The jump lands on the first sample of the regular grid past the brick, so
// the samples that are taken are exactly those taken without skipping. No branch: llvmpipe predicates
// branches anyway, so the skip is arithmetic and the saving is in loop iterations.

#ifdef SKIPPING
struct SkipState
{
    vec3 sgn; // 1 where the ray moves up a brick axis, else 0
    vec3 inv; // 1 / ray direction in brick units
};

SkipState skipBegin(Ray r)
{
    vec3 qd = r.dir * u_brickScale;
    SkipState s;
    s.sgn = step(0.0, qd);
    s.inv = (s.sgn * 2.0 - 1.0) / max(abs(qd), vec3(1e-20));
    return s;
}

// blendSkipsBrick (1.0: the ray's state so far makes the current brick unable to change it) adds the brick to
// the static distance; blendSkipped learns how many samples were left out (the average counts them).
void skipEmpty(SkipState s, Ray r, float t0, int kEnd, inout int k, inout vec3 y, inout BlendState state)
{
    vec3 q = y * u_brickScale;
    vec2 occ = textureLod(u_occupancy, q * u_occScale, 0.0).rg;
    float dist = max(floor(occ.r * 255.0 + 0.5), blendSkipsBrick(state, occ.g)) * blendMaySkip(state);
    vec3 bound = floor(q) + mix(vec3(1.0 - dist), vec3(dist), s.sgn);
    vec3 tq = (bound - q) * s.inv;
    float tExit = max(min(min(tq.x, tq.y), tq.z), 0.0);
    float jump = dist > 0.5 ? max(ceil(tExit / u_step) - BLEND_SKIP_LANDS_BEFORE, 0.0) : 0.0;
    jump = min(jump, min(float(kEnd + 1 - k), 65535.0));
    blendSkipped(state, occ.g, jump);
    k += int(jump);
    y = r.origin + r.dir * (t0 + float(k) * u_step);
}
#else
struct SkipState
{
    float unused;
};

SkipState skipBegin(Ray r)
{
    return SkipState(0.0);
}

void skipEmpty(SkipState s, Ray r, float t0, int kEnd, inout int k, inout vec3 y, inout BlendState state)
{
}
#endif
