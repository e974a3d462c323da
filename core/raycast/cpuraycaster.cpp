// SPDX-License-Identifier: MIT
#include "core/raycast/cpuraycaster.h"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace palpate {

namespace {
constexpr float ertThreshold = 1.0f - 1.0f / 255.0f; // VTK 9.1's early ray termination
constexpr float gradientEpsilon2 = 1e-14f;
// The average sums its samples' TF coordinates in units of 1/65536 (a sixteenth of a 4096-entry table's step), as
// integers, so that the GL renderer's skipping can add a constant brick's n samples as one product n * q and still
// reach the very same sum (resources/shaders/blend_projection.glsl).
constexpr float averageQuantum = 65536.0f;

std::uint8_t toByte(float v)
{
    return std::uint8_t(std::lround(std::clamp(v, 0.0f, 1.0f) * 255.0f));
}
} // namespace

CpuRayCaster::CpuRayCaster(ConstVolumePtr volume, const TransferFunction &tf, const RenderSettings &settings,
    const DisplacementField *field, int tableSize)
    : m_volume(std::move(volume)), m_settings(settings), m_tableSize(std::max(2, tableSize)), m_tf(tf)
{
    if (field && !field->isEmpty() && !field->isZero()) {
        m_field = field;
        m_corrections = gradientCorrections(*field);
        m_start = &field->inverseStart(); // solved here, before the rays fan out over threads
    }
    if (!m_volume)
        return;
    m_box = glm::vec3(m_volume->geometry().boxSizeMm());
    m_lo = m_volume->minValue();
    m_hi = m_volume->maxValue();
    bake();
}

void CpuRayCaster::matchSourceVolume(const Volume &source)
{
    m_lo = source.minValue();
    m_hi = source.maxValue();
    m_baseMinSpacing = source.geometry().minSpacing();
    bake();
}

void CpuRayCaster::bake()
{
    if (!m_volume)
        return;
    const RayFrame f = makeRayFrame(m_volume->geometry(), baseMinSpacing(), Camera {}, 1.0, m_settings, 0.0);
    const double exponent = m_settings.blendMode == BlendMode::Composite ? double(f.opacityExponent) : 1.0;
    m_table = bakeTfTable(m_tf, m_lo, m_hi, m_tableSize, exponent);
}

double CpuRayCaster::baseMinSpacing() const
{
    if (m_baseMinSpacing > 0.0)
        return m_baseMinSpacing;
    return m_volume ? m_volume->geometry().minSpacing() : 1.0;
}

RayFrame CpuRayCaster::frameFor(const Camera &camera, double aspect) const
{
    glm::dvec3 lo(0.0), hi(0.0);
    if (m_field) {
        glm::dvec3 outLo, outHi;
        outwardExtentMm(*m_field, outLo, outHi);
        rayGrowthMm(outLo, outHi, double(m_field->maxMagnitude()), std::clamp(m_settings.inverseIterations, 1, 16),
            baseMinSpacing(), lo, hi);
    }
    return makeRayFrame(m_volume->geometry(), baseMinSpacing(), camera, aspect, m_settings, lo, hi);
}

glm::vec4 CpuRayCaster::lookup(float tc) const
{
    return m_table.lookup(double(tc) * double(m_tableSize) - 0.5);
}

glm::vec3 CpuRayCaster::restPosition(const glm::vec3 &y, glm::vec3 *lastArg) const
{
    // DisplacementField::inverse in texture units: the inverse start s at y, then Newton steps.
    glm::vec3 x = y;
    glm::vec3 arg = y;
    if (m_field && m_settings.inverseIterations >= 1) {
        const glm::dvec3 yb = glm::dvec3(y * m_box);
        glm::dvec3 xb = yb + m_field->sampleNodes(*m_start, yb);
        glm::dvec3 argb = yb;
        for (int i = 1; i < m_settings.inverseIterations; ++i) {
            argb = xb;
            xb = m_field->newtonStep(yb, xb);
        }
        x = glm::vec3(xb) / m_box;
        arg = glm::vec3(argb) / m_box;
    }
    if (lastArg)
        *lastArg = arg;
    return x;
}

float CpuRayCaster::valueAt(const glm::vec3 &x) const
{
    const glm::dvec3 index = glm::dvec3(x) * glm::dvec3(m_volume->dims()) - 0.5;
    const double u = m_table.coordinate(m_volume->sampleLinear(index));
    return float((u + 0.5) / double(m_tableSize));
}

CpuRayCaster::Sample CpuRayCaster::sampleAt(const glm::vec3 &y) const
{
    Sample s;
    s.rest = restPosition(y, &s.lastArg);
    s.value = valueAt(s.rest);
    if (m_field) {
        const bool in = glm::all(glm::greaterThanEqual(s.rest, glm::vec3(0.0f)))
            && glm::all(glm::lessThanEqual(s.rest, glm::vec3(1.0f)));
        s.inside = in ? 1.0f : 0.0f;
    }
    return s;
}

glm::vec3 CpuRayCaster::gradientAt(const RayFrame &f, const glm::vec3 &x, const glm::vec3 &lastArg) const
{
    // Central differences at the rest position; under deformation corrected to deformed space by the
    // interpolated C = J^-T - I (core/raycast/deformedsampling.h), taken where the last iteration sampled u.
    glm::vec3 g(0.0f);
    for (int a = 0; a < 3; ++a) {
        glm::vec3 d(0.0f);
        d[a] = f.gradDelta[a];
        g[a] = (valueAt(x + d) - valueAt(x - d)) * f.gradScale[a];
    }
    if (m_field)
        g += sampleGradientCorrection(*m_field, m_corrections, glm::dvec3(lastArg * m_box)) * g;
    return g;
}

glm::vec3 CpuRayCaster::shade(const RayFrame &f, const glm::vec3 &rgb, const glm::vec3 &gradient) const
{
    const ShadingMaterial &m = m_settings.material;
    const glm::vec3 n = gradient / std::sqrt(std::max(glm::dot(gradient, gradient), gradientEpsilon2));
    const float ndl = std::abs(glm::dot(n, f.lightDir)); // two-sided headlight: light = view, so H = L
    const glm::vec3 c = rgb * (m.ambient + m.diffuse * ndl) + glm::vec3(m.specular * std::pow(ndl, m.specularPower));
    return glm::min(c, glm::vec3(1.0f));
}

glm::vec3 CpuRayCaster::castRay(const RayFrame &f, const TexRay &ray, float jitter) const
{
    const glm::vec3 bg = m_settings.background;
    float tNear = 0.0f, tFar = 0.0f;
    if (!f.span(ray, tNear, tFar))
        return bg;
    const float t0 = tNear + jitter * f.step;
    const int kEnd = int(std::floor((tFar - t0) / f.step));
    auto position = [&](float t) { return ray.origin + ray.dir * t; };

    switch (m_settings.blendMode) {
    case BlendMode::Composite: {
        glm::vec4 acc(0.0f);
        for (int k = 0; k <= kEnd; ++k) {
            const glm::vec3 y = position(t0 + float(k) * f.step);
            const Sample s = sampleAt(y);
            glm::vec4 c = lookup(s.value);
            const float a = c.a * s.inside;
            glm::vec3 rgb(c);
            if (m_settings.shading)
                rgb = shade(f, rgb, gradientAt(f, s.rest, s.lastArg));
            acc += glm::vec4(rgb * a, a) * (1.0f - acc.a);
            if (acc.a > ertThreshold)
                break;
        }
        return glm::vec3(acc) + (1.0f - acc.a) * bg;
    }
    case BlendMode::Maximum:
    case BlendMode::Minimum:
    case BlendMode::Average: {
        float m = m_settings.blendMode == BlendMode::Maximum
            ? -1e30f
            : (m_settings.blendMode == BlendMode::Minimum ? 1e30f : 0.0f);
        float count = 0.0f;
        std::uint64_t sum = 0; // the average's, in averageQuantum units: integer sums are exact in any order
        for (int k = 0; k <= kEnd; ++k) {
            const Sample s = sampleAt(position(t0 + float(k) * f.step));
            if (s.inside == 0.0f)
                continue;
            if (m_settings.blendMode == BlendMode::Maximum)
                m = std::max(m, s.value);
            else if (m_settings.blendMode == BlendMode::Minimum)
                m = std::min(m, s.value);
            else
                sum += std::uint32_t(std::clamp(s.value, 0.0f, 1.0f) * averageQuantum + 0.5f);
            count += 1.0f;
        }
        if (count == 0.0f)
            return bg;
        if (m_settings.blendMode == BlendMode::Average)
            m = float(double(sum) / (double(averageQuantum) * double(count)));
        const glm::vec4 c = lookup(m);
        return glm::vec3(c) * c.a + (1.0f - c.a) * bg;
    }
    case BlendMode::Isosurface: {
        const float iso = float((m_table.coordinate(m_settings.isoValue) + 0.5) / double(m_tableSize));
        float prev = 0.0f;
        bool prevValid = false;
        for (int k = 0; k <= kEnd; ++k) {
            const float t = t0 + float(k) * f.step;
            const Sample s = sampleAt(position(t));
            const bool valid = s.inside > 0.0f;
            if (valid && prevValid && ((prev < iso) != (s.value < iso))) {
                const float tHit = t - f.step + f.step * (iso - prev) / (s.value - prev);
                glm::vec3 rgb(lookup(iso));
                if (m_settings.shading) {
                    glm::vec3 lastArg;
                    const glm::vec3 x = restPosition(position(tHit), &lastArg);
                    rgb = shade(f, rgb, gradientAt(f, x, lastArg));
                }
                return rgb;
            }
            prev = s.value;
            prevValid = valid;
        }
        return bg;
    }
    }
    return bg;
}

glm::vec3 CpuRayCaster::castPixel(const RayFrame &f, int x, int yFromTop, int width, int height) const
{
    const float j = m_settings.jitter ? jitterHash(x, height - 1 - yFromTop) : 0.0f;
    return castRay(f, f.ray(pixelToNdc(x, yFromTop, width, height)), j);
}

RgbaImage CpuRayCaster::render(const Camera &camera, int width, int height) const
{
    RgbaImage img(width, height);
    if (!m_volume || width <= 0 || height <= 0)
        return img;
    const RayFrame f = frameFor(camera, double(width) / double(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 c = castPixel(f, x, y, width, height);
            std::uint8_t *p = img.pixel(x, y);
            p[0] = toByte(c.r);
            p[1] = toByte(c.g);
            p[2] = toByte(c.b);
            p[3] = 255;
        }
    return img;
}

std::optional<glm::dvec3> CpuRayCaster::pickFirstVisible(const Ray &rayLps, float threshold) const
{
    if (!m_volume)
        return std::nullopt;
    Camera cam;
    cam.position = rayLps.origin;
    cam.focalPoint = rayLps.origin + rayLps.direction;
    cam.viewUp = std::abs(rayLps.direction.z) < 0.9 ? glm::dvec3(0, 0, 1) : glm::dvec3(0, 1, 0);
    const RayFrame f = frameFor(cam, 1.0);
    const TexRay ray = f.ray(glm::vec2(0.0f));
    float tNear = 0.0f, tFar = 0.0f;
    if (!f.span(ray, tNear, tFar))
        return std::nullopt;
    // Always the composite table's opacity, so "visible" means what composite rendering shows.
    const TfTable table = bakeTfTable(m_tf, m_lo, m_hi, m_tableSize, f.opacityExponent);
    const int kEnd = int(std::floor((tFar - tNear) / f.step));
    float acc = 0.0f;
    for (int k = 0; k <= kEnd; ++k) {
        const float t = tNear + float(k) * f.step;
        const Sample s = sampleAt(ray.origin + ray.dir * t);
        const float a = table.lookup(double(s.value) * double(m_tableSize) - 0.5).a * s.inside;
        acc += (1.0f - acc) * a;
        if (acc >= threshold)
            return rayLps.origin + rayLps.direction * double(t);
    }
    return std::nullopt;
}

} // namespace palpate
