// SPDX-License-Identifier: MIT
// First crossing of the threshold, refined linearly between the two samples; shaded once, after the loop.

struct BlendState
{
    float prev;
    float prevValid;
    float tHit;
    bool hit;
};

BlendState blendBegin()
{
    return BlendState(0.0, 0.0, 0.0, false);
}

bool blendStep(inout BlendState s, Ray ray, float t, vec3 y, float valid, int iterations)
{
    vec3 x;
    float inside;
    float v = sampleValue(y, iterations, x, inside);
    float ok = inside * valid;
    if (ok > 0.0 && s.prevValid > 0.0 && ((s.prev < u_iso) != (v < u_iso))) {
        s.tHit = t - u_step + u_step * (u_iso - s.prev) / (v - s.prev);
        s.hit = true;
    }
    s.prev = v;
    s.prevValid = ok;
    return s.hit;
}

vec3 blendEnd(BlendState s, Ray ray)
{
    if (!s.hit)
        return u_background;
    vec3 rgb = textureLod(u_tf, u_iso, 0.0).rgb;
#ifdef SHADING
    vec3 y = ray.origin + ray.dir * s.tHit;
    rgb = shade(rgb, gradientOf(y));
#endif
    return rgb;
}

// Skipping: the static occupancy marks bricks whose every sample lies below the threshold (render/occupancytexture.h).
// The crossing test reads the previous sample, so a skip lands on the last sample it would leave out (below the
// threshold, as the skipped bricks' all are), and the first sample of the ray may be skipped but no sample right
// after one at or above the threshold (a crossing downwards may follow it): the samples compared are those compared
// without skipping. Exact.
float blendSkipsBrick(BlendState s, float bound)
{
    return 0.0;
}

float blendMaySkip(BlendState s)
{
    return s.prevValid > 0.0 && s.prev >= u_iso ? 0.0 : 1.0;
}

const float BLEND_SKIP_LANDS_BEFORE = 1.0;

void blendSkipped(inout BlendState s, float bound, float samples)
{
}
