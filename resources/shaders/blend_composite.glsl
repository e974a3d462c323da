// SPDX-License-Identifier: MIT
// Front-to-back emission-absorption; the TF texture's opacity is already corrected for the step.

struct BlendState
{
    vec4 acc;
};

BlendState blendBegin()
{
    return BlendState(vec4(0.0));
}

bool blendStep(inout BlendState s, Ray ray, float t, vec3 y, float valid, int iterations)
{
    vec3 x;
    float inside;
#ifdef SHADING
    vec3 g;
    vec4 c = textureLod(u_tf, sampleValueGradient(y, iterations, x, inside, g), 0.0);
    c.rgb = shade(c.rgb, g);
#else
    vec4 c = textureLod(u_tf, sampleValue(y, iterations, x, inside), 0.0);
#endif
    float a = c.a * inside * valid;
    s.acc += vec4(c.rgb * a, a) * (1.0 - s.acc.a);
    return s.acc.a > ERT_THRESHOLD;
}

vec3 blendEnd(BlendState s, Ray ray)
{
    return s.acc.rgb + (1.0 - s.acc.a) * u_background;
}

// Skipping: only the static occupancy (what the table shows as empty), nothing the ray has seen.
// Whether the ray's state lets it skip at all, and how many samples before the first one past the skipped bricks a
// skip lands (blend_iso.glsl needs the last of them): any state, none.
float blendMaySkip(BlendState s)
{
    return 1.0;
}

const float BLEND_SKIP_LANDS_BEFORE = 0.0;

float blendSkipsBrick(BlendState s, float bound)
{
    return 0.0;
}

void blendSkipped(inout BlendState s, float bound, float samples)
{
}
