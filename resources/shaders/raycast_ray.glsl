// SPDX-License-Identifier: MIT
// Extension point "ray": the pixel's ray and the part of it to sample (RayFrame::ray / RayFrame::span).

struct Ray
{
    vec3 origin;
    vec3 dir;
};

Ray pixelRay(vec2 fragCoord)
{
    vec2 ndc = fragCoord / u_viewport * 2.0 - 1.0;
    Ray r;
    if (u_ortho) {
        r.origin = u_eye + u_right * ndc.x + u_up * ndc.y;
        r.dir = u_forward;
    } else {
        r.origin = u_eye;
        r.dir = (u_forward + u_right * ndc.x + u_up * ndc.y) * inversesqrt(1.0 + ndc.x * ndc.x * u_rightLen2 + ndc.y * ndc.y * u_upLen2);
    }
    return r;
}

bool raySpan(Ray r, out float tNear, out float tFar)
{
    vec3 sgn = step(0.0, r.dir) * 2.0 - 1.0;
    vec3 inv = sgn / max(abs(r.dir), vec3(1e-20));
    vec3 ta = (u_boundsMin - r.origin) * inv;
    vec3 tb = (u_boundsMax - r.origin) * inv;
    vec3 lo = min(ta, tb);
    vec3 hi = max(ta, tb);
    tNear = max(max(lo.x, lo.y), max(lo.z, 0.0));
    tFar = min(min(hi.x, hi.y), hi.z);
#ifdef CLIP_PLANE
    float dn = dot(u_clipPlane.xyz, r.dir);
    float on = dot(u_clipPlane.xyz, r.origin) + u_clipPlane.w;
    float tc = -on / dn;
    if (dn > 0.0)
        tNear = max(tNear, tc);
    else if (dn < 0.0)
        tFar = min(tFar, tc);
    else if (on < 0.0)
        tFar = -1.0;
#endif
    return tNear < tFar;
}

float rayJitter(vec2 fragCoord)
{
#ifdef JITTER
    // jitterHash() in core/raycast/rayframe.cpp
    uvec2 p = uvec2(fragCoord);
    uint h = p.x * 1973u + p.y * 9277u + 26699u;
    h = (h ^ (h >> 16)) * 0x7feb352du;
    h = (h ^ (h >> 15)) * 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0 / 16777216.0);
#else
    return 0.0;
#endif
}
