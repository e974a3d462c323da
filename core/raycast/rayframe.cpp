// SPDX-License-Identifier: MIT
#include "core/raycast/rayframe.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace palpate {

TexRay RayFrame::ray(const glm::vec2 &ndc) const
{
    TexRay r;
    if (orthographic) {
        r.origin = eye + right * ndc.x + up * ndc.y;
        r.dir = forward;
    } else {
        r.origin = eye;
        r.dir = (forward + right * ndc.x + up * ndc.y)
            / std::sqrt(1.0f + ndc.x * ndc.x * rightLen2 + ndc.y * ndc.y * upLen2);
    }
    return r;
}

bool RayFrame::span(const TexRay &r, float &tNear, float &tFar) const
{
    // Slab test; the shader does the same with min/max over the three axes.
    const glm::vec3 sgn(r.dir.x >= 0.0f ? 1.0f : -1.0f, r.dir.y >= 0.0f ? 1.0f : -1.0f, r.dir.z >= 0.0f ? 1.0f : -1.0f);
    const glm::vec3 inv = sgn / glm::max(glm::abs(r.dir), glm::vec3(1e-20f));
    const glm::vec3 ta = (boundsMin - r.origin) * inv;
    const glm::vec3 tb = (boundsMax - r.origin) * inv;
    const glm::vec3 lo = glm::min(ta, tb);
    const glm::vec3 hi = glm::max(ta, tb);
    tNear = std::max(std::max(lo.x, lo.y), std::max(lo.z, 0.0f));
    tFar = std::min(std::min(hi.x, hi.y), hi.z);
    if (clipEnabled) {
        const float dn = glm::dot(glm::vec3(clipPlane), r.dir);
        const float on = glm::dot(glm::vec3(clipPlane), r.origin) + clipPlane.w;
        const float tc = -on / dn;
        if (dn > 0.0f)
            tNear = std::max(tNear, tc);
        else if (dn < 0.0f)
            tFar = std::min(tFar, tc);
        else if (on < 0.0f)
            tFar = -1.0f;
    }
    return tNear < tFar;
}

RayFrame makeRayFrame(const VolumeGeometry &g, double baseMinSpacing, const Camera &camera, double aspect,
    const RenderSettings &s, double maxDisplacementMm)
{
    const glm::dvec3 grow(std::max(0.0, maxDisplacementMm));
    return makeRayFrame(g, baseMinSpacing, camera, aspect, s, grow, grow);
}

RayFrame makeRayFrame(const VolumeGeometry &g, double baseMinSpacing, const Camera &camera, double aspect,
    const RenderSettings &s, const glm::dvec3 &growLoMm, const glm::dvec3 &growHiMm)
{
    const glm::dvec3 box = g.boxSizeMm();
    const glm::dmat3 dinv = glm::inverse(g.direction);
    // texture(p) = (D^-1 (p - o) + s/2) / box: voxel 0's centre sits half a voxel inside the box.
    auto toTex = [&](const glm::dvec3 &p) { return (dinv * (p - g.origin) + 0.5 * g.spacing) / box; };
    auto dirToTex = [&](const glm::dvec3 &v) { return (dinv * v) / box; };

    RayFrame f;
    const glm::dvec2 scale = camera.imagePlaneScale(aspect);
    f.orthographic = camera.orthographic;
    f.eye = glm::vec3(toTex(camera.position));
    f.forward = glm::vec3(dirToTex(camera.direction()));
    f.right = glm::vec3(dirToTex(camera.right() * scale.x));
    f.up = glm::vec3(dirToTex(camera.up() * scale.y));
    f.rightLen2 = float(scale.x * scale.x);
    f.upLen2 = float(scale.y * scale.y);

    glm::dvec3 lo = -glm::max(growLoMm, 0.0) / box;
    glm::dvec3 hi = 1.0 + glm::max(growHiMm, 0.0) / box;
    if (s.crop.enabled) {
        lo = glm::max(lo, glm::min(s.crop.min, s.crop.max));
        hi = glm::min(hi, glm::max(s.crop.min, s.crop.max));
    }
    f.boundsMin = glm::vec3(lo);
    f.boundsMax = glm::vec3(hi);

    if (s.clip.enabled && glm::length(s.clip.normal) > 0.0) {
        // p(t) = A t + c with A = D diag(box), c = o - D s/2; keep dot(p - p0, n) >= 0.
        const glm::dvec3 n = glm::normalize(s.clip.normal);
        const glm::dmat3 a
            = g.direction * glm::dmat3(glm::dvec3(box.x, 0, 0), glm::dvec3(0, box.y, 0), glm::dvec3(0, 0, box.z));
        const glm::dvec3 c = g.origin - g.direction * (0.5 * g.spacing);
        f.clipEnabled = true;
        f.clipPlane = glm::vec4(glm::vec3(glm::transpose(a) * n), float(glm::dot(c - s.clip.point, n)));
    }

    const double minSpacing = baseMinSpacing > 0.0 ? baseMinSpacing : g.minSpacing();
    const double step = std::max(1e-6, s.sampleDistance * std::max(1.0, s.lodSampleScale) * minSpacing);
    const double unit = std::max(1e-6, s.opacityUnitDistance * minSpacing);
    f.step = float(step);
    f.opacityExponent = float(step / unit);
    f.gradDelta = glm::vec3(1.0 / glm::dvec3(g.dims));
    f.gradScale = glm::vec3(glm::dvec3(g.dims) / (2.0 * box));
    f.lightDir = glm::vec3(glm::normalize(dinv * -camera.direction()));
    return f;
}

std::optional<glm::dvec3> rayEntryPoint(const VolumeGeometry &g, const Ray &ray, double growMm)
{
    const glm::dmat3 dinv = glm::inverse(g.direction);
    const glm::dvec3 o = dinv * (ray.origin - g.origin) + 0.5 * g.spacing; // box millimetres
    const glm::dvec3 d = dinv * ray.direction;
    const glm::dvec3 lo(-growMm), hi = g.boxSizeMm() + growMm;
    double tNear = 0.0, tFar = std::numeric_limits<double>::infinity();
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-15) {
            if (o[a] < lo[a] || o[a] > hi[a])
                return std::nullopt;
            continue;
        }
        double t0 = (lo[a] - o[a]) / d[a], t1 = (hi[a] - o[a]) / d[a];
        if (t0 > t1)
            std::swap(t0, t1);
        tNear = std::max(tNear, t0);
        tFar = std::min(tFar, t1);
    }
    if (!(tNear <= tFar))
        return std::nullopt;
    return ray.origin + ray.direction * tNear;
}

glm::vec2 pixelToNdc(int x, int yFromTop, int width, int height)
{
    const int yb = height - 1 - yFromTop;
    return { (float(x) + 0.5f) / float(width) * 2.0f - 1.0f, (float(yb) + 0.5f) / float(height) * 2.0f - 1.0f };
}

float jitterHash(int x, int y)
{
    // PCG-style integer hash; the shader computes the same with uint arithmetic.
    std::uint32_t h = std::uint32_t(x) * 1973u + std::uint32_t(y) * 9277u + 26699u;
    h = (h ^ (h >> 16)) * 0x7feb352du;
    h = (h ^ (h >> 15)) * 0x846ca68bu;
    h ^= h >> 16;
    return float(h >> 8) * (1.0f / 16777216.0f);
}

} // namespace palpate
