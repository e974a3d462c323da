// SPDX-License-Identifier: MIT
#include "render/sliceresampler.h"

#include "core/deform/deformationgrid.h"
#include "core/deform/jacobian.h"
#include "core/deform/nodeinterpolation.h"
#include "core/trilinear.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>
#include <vector>

namespace palpate {

namespace {

// Volume::sampleLinear (the same trilinearClamped) inside the box [-0.5, n - 0.5]; nullopt outside it (where the
// texture has nothing, so the shader's ray sees nothing either).
template<typename T> inline std::optional<double> sampleBox(const T *d, const glm::ivec3 &n, const glm::dvec3 &index)
{
    if (index.x < -0.5 || index.y < -0.5 || index.z < -0.5 || index.x > n.x - 0.5 || index.y > n.y - 0.5
        || index.z > n.z - 0.5)
        return std::nullopt;
    return trilinearClamped(d, n, index);
}

// DisplacementField::sample and ::inverse (the same NodeInterpolation), with the field's pointers and the
// interpolation's set-up taken once, outside the pixel loop.
class FieldSampler
{
public:
    explicit FieldSampler(const DisplacementField &f)
        : m_u(f.values().data()), m_s(f.inverseStart().data()), m_interpolation(f.nodes(), f.nodeSpacingMm())
    {
    }
    glm::dvec3 sample(const glm::dvec3 &boxMm) const { return m_interpolation.at(m_u, boxMm); }
    glm::dvec3 inverse(const glm::dvec3 &y, int iterations) const
    {
        return m_interpolation.inverse(m_u, m_s, y, iterations);
    }

private:
    const glm::vec3 *m_u;
    const glm::vec3 *m_s;
    NodeInterpolation m_interpolation;
};

QRgb heatColour(double t)
{
    // black-body style ramp: transparent -> red -> yellow
    t = std::clamp(t, 0.0, 1.0);
    const int r = 255;
    const int g = int(255.0 * std::clamp(2.0 * t - 0.6, 0.0, 1.0));
    return qRgb(r, g, 0);
}

} // namespace

SliceResampler::SliceResampler(const Volume &volume, const DisplacementField *field, int inverseIterations)
    : m_volume(volume), m_iterations(std::max(0, inverseIterations))
{
    const VolumeGeometry &g = volume.geometry();
    m_lpsToBox = glm::inverse(g.direction);
    m_lpsOrigin = g.origin;
    m_halfSpacing = 0.5 * g.spacing;
    if (field && !field->isEmpty()) {
        const Support sup = supportOf(*field);
        m_heatMax = sup.maxLength;
        if (sup.hi.x >= 0) {
            m_field = field;
            m_supportMin = glm::dvec3(sup.lo - 1);
            m_supportMax = glm::dvec3(sup.hi + 1);
        }
    }
}

SliceResampler::Support SliceResampler::supportOf(const DisplacementField &field)
{
    // The three slice views and the cursor read-out ask for the same field many times between changes: scan
    // its nodes once per revision (a 128³ grid has two million).
    static std::mutex mutex;
    static std::uint64_t cachedRevision = 0;
    static Support cached;
    const std::lock_guard lock(mutex);
    if (cachedRevision == field.revision())
        return cached;
    Support s;
    s.lo = glm::ivec3(std::numeric_limits<int>::max());
    s.hi = glm::ivec3(-1);
    const glm::ivec3 n = field.nodes();
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const glm::vec3 &u = field.at(field.nodeIndex(a, b, c));
                if (u != glm::vec3(0.0f)) {
                    s.lo = glm::min(s.lo, glm::ivec3(a, b, c));
                    s.hi = glm::max(s.hi, glm::ivec3(a, b, c));
                    s.maxLength = std::max(s.maxLength, double(glm::length(u)));
                }
            }
    cachedRevision = field.revision();
    cached = s;
    return s;
}

bool SliceResampler::identityAt(const glm::dvec3 &yBox) const
{
    if (!m_field)
        return true;
    const glm::dvec3 g = glm::clamp(yBox / m_field->nodeSpacingMm(), glm::dvec3(0.0), glm::dvec3(m_field->nodes() - 1));
    return glm::any(glm::lessThanEqual(g, m_supportMin)) || glm::any(glm::greaterThanEqual(g, m_supportMax));
}

glm::dvec3 SliceResampler::inverseBox(const glm::dvec3 &yBox) const
{
    return identityAt(yBox) ? yBox : m_field->inverse(yBox, m_iterations);
}

glm::dvec3 SliceResampler::restPosition(const glm::dvec3 &deformedLps) const
{
    const VolumeGeometry &g = m_volume.geometry();
    return DeformationGrid::lpsFromBoxMm(g, inverseBox(DeformationGrid::boxMmFromLps(g, deformedLps)));
}

glm::dvec3 SliceResampler::deformedPosition(const glm::dvec3 &restLps) const
{
    const VolumeGeometry &g = m_volume.geometry();
    const glm::dvec3 x = DeformationGrid::boxMmFromLps(g, restLps);
    return m_field ? DeformationGrid::lpsFromBoxMm(g, m_field->forward(x)) : restLps;
}

std::optional<double> SliceResampler::deformedValue(const glm::dvec3 &deformedLps) const
{
    const VolumeGeometry &g = m_volume.geometry();
    const glm::dvec3 x = inverseBox(DeformationGrid::boxMmFromLps(g, deformedLps));
    return dispatchVoxelType(m_volume.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        return sampleBox(m_volume.dataAs<T>(), g.dims, x / g.spacing - 0.5);
    });
}

void SliceResampler::render(
    QImage &image, const QRect &rect, const SliceFrame &frame, const SliceStyle &style, int inverseStep) const
{
    const QRect r = rect.intersected(image.rect());
    if (r.isEmpty())
        return;
    const VolumeGeometry &g = m_volume.geometry();
    // Box mm is affine in the pixel coordinates: b(x, y) = b0 + x * bx + y * by.
    const glm::dvec3 b0 = m_lpsToBox * (frame.origin - m_lpsOrigin) + m_halfSpacing;
    const glm::dvec3 bx = m_lpsToBox * frame.right;
    const glm::dvec3 by = m_lpsToBox * frame.down;
    const double lo = style.level - 0.5 * style.window;
    const double scale = 255.0 / std::max(style.window, 1e-12);
    const double heatMax = style.heatMaxMm > 0.0 ? style.heatMaxMm : m_heatMax;
    const bool heat = style.heatMap && m_field && heatMax > 0.0;
    const bool fold = style.foldWarning && m_field;
    const glm::dvec3 invSpacing = 1.0 / g.spacing;
    const std::optional<FieldSampler> sampler = m_field ? std::optional<FieldSampler>(*m_field) : std::nullopt;

    const int step = std::max(1, inverseStep);
    // Detach the image here, once: scanLine() on a shared QImage detaches, and bands calling it from several threads
    // at once would each write into their own copy (a race that dropped pixels whenever a caller held a copy).
    (void)image.bits();

    dispatchVoxelType(m_volume.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        const T *data = m_volume.dataAs<T>();
        // One band of `step` rows (aligned to the image, so partial renders agree with full ones). With step > 1
        // the inverse is taken once per step×step block, at its top-left pixel, and its offset X − y reused for
        // the block's moved pixels; the volume is still sampled at every pixel and unmoved pixels stay exact.
        auto band = [&](int bandIndex) {
            const int y0 = std::max(r.top(), bandIndex * step), y1 = std::min(r.bottom(), bandIndex * step + step - 1);
            const int bx0 = r.left() / step;
            std::vector<glm::dvec3> offset(step > 1 ? std::size_t(r.right() / step - bx0 + 1) : 0);
            std::vector<char> have(offset.size(), 0);
            for (int y = y0; y <= y1; ++y) {
                auto *line = reinterpret_cast<QRgb *>(image.scanLine(y));
                for (int x = r.left(); x <= r.right(); ++x) {
                    const glm::dvec3 yBox = b0 + double(x) * bx + double(y) * by;
                    const bool identity = identityAt(yBox);
                    glm::dvec3 xBox = yBox;
                    if (!identity && step == 1) {
                        xBox = sampler->inverse(yBox, m_iterations);
                    } else if (!identity) {
                        const std::size_t b = std::size_t(x / step - bx0);
                        if (!have[b]) {
                            const glm::dvec3 anchor = b0 + double(x / step * step) * bx + double(bandIndex * step) * by;
                            offset[b] = sampler->inverse(anchor, m_iterations) - anchor;
                            have[b] = 1;
                        }
                        xBox = yBox + offset[b];
                    }
                    const std::optional<double> v = sampleBox(data, g.dims, xBox * invSpacing - 0.5);
                    if (!v) {
                        line[x] = qRgba(0, 0, 0, 255);
                        continue;
                    }
                    const int grey = int(std::clamp((*v - lo) * scale, 0.0, 255.0));
                    int cr = grey, cg = grey, cb = grey;
                    if (!identity && heat) {
                        const double t = glm::length(sampler->sample(xBox)) / heatMax;
                        if (t > 0.01) {
                            const QRgb h = heatColour(t);
                            const double a = 0.65 * std::min(1.0, t * 1.5);
                            cr = int(cr * (1 - a) + qRed(h) * a);
                            cg = int(cg * (1 - a) + qGreen(h) * a);
                            cb = int(cb * (1 - a) + qBlue(h) * a);
                        }
                    }
                    if (!identity && fold && Jacobian::determinantAt(*m_field, xBox) <= 0.0) {
                        cr = 255;
                        cg = grey / 3;
                        cb = 255;
                    }
                    line[x] = qRgba(cr, cg, cb, 255);
                }
            }
        };
        const int firstBand = r.top() / step, lastBand = r.bottom() / step;
        if (r.width() * r.height() < 16384) {
            for (int b = firstBand; b <= lastBand; ++b)
                band(b);
            return;
        }
        std::vector<int> bands(std::size_t(lastBand - firstBand + 1));
        for (std::size_t i = 0; i < bands.size(); ++i)
            bands[i] = firstBand + int(i);
        QtConcurrent::blockingMap(bands, [&](int b) { band(b); });
    });
}

} // namespace palpate
