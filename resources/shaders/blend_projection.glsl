// SPDX-License-Identifier: MIT
// Maximum, minimum or average intensity projection of the value, classified once at the end.

struct BlendState
{
    float m;
    float count;
};

BlendState blendBegin()
{
#if defined(BLEND_MIP)
    return BlendState(-1e30, 0.0);
#elif defined(BLEND_MINIP)
    return BlendState(1e30, 0.0);
#else
    return BlendState(0.0, 0.0);
#endif
}

bool blendStep(inout BlendState s, Ray ray, float t, vec3 y, float valid, int iterations)
{
    vec3 x;
    float inside;
    float v = sampleValue(y, iterations, x, inside);
    bool use = inside * valid > 0.0;
#if defined(BLEND_MIP)
    s.m = use ? max(s.m, v) : s.m;
#elif defined(BLEND_MINIP)
    s.m = use ? min(s.m, v) : s.m;
#else
    s.m += use ? v : 0.0;
#endif
    s.count += use ? 1.0 : 0.0;
    return false;
}

vec3 blendEnd(BlendState s, Ray ray)
{
    if (s.count == 0.0)
        return u_background;
#if defined(BLEND_AVERAGE)
    s.m /= s.count;
#endif
    vec4 c = textureLod(u_tf, s.m, 0.0);
    return c.rgb * c.a + (1.0 - c.a) * u_background;
}
