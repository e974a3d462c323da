// SPDX-License-Identifier: MIT
#include "core/deform/nodematerial.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace palpate {

namespace {
// Voxels read per axis of a node's cell at most: the cell's range is then a sampled range, which is enough for
// a classification (a thin sheet of tissue is still seen; the node's own value is read exactly).
constexpr int maxReadsPerAxis = 8;
} // namespace

void NodeMaterial::build(const Volume &volume, const glm::ivec3 &nodes)
{
    m_nodes = nodes;
    const std::size_t count = std::size_t(nodes.x) * std::size_t(nodes.y) * std::size_t(nodes.z);
    m_centre.assign(count, 0.0f);
    m_min.assign(count, 0.0f);
    m_max.assign(count, 0.0f);
    const VolumeGeometry &g = volume.geometry();
    const glm::dvec3 box = g.boxSizeMm();
    const glm::dvec3 h = box / glm::dvec3(glm::max(nodes - 1, glm::ivec3(1)));
    std::vector<int> planes(std::size_t(nodes.z));
    std::iota(planes.begin(), planes.end(), 0);
    QtConcurrent::blockingMap(planes, [&](int c) {
        for (int b = 0; b < nodes.y; ++b)
            for (int a = 0; a < nodes.x; ++a) {
                const glm::dvec3 rest = glm::dvec3(a, b, c) * h;
                const std::size_t i
                    = std::size_t(a) + std::size_t(nodes.x) * (std::size_t(b) + std::size_t(nodes.y) * std::size_t(c));
                m_centre[i] = float(volume.sampleLinear(rest / g.spacing - 0.5));
                // The voxels whose centres lie within one node spacing of the node: its trilinear support.
                const glm::ivec3 lo
                    = glm::clamp(glm::ivec3(glm::ceil((rest - h) / g.spacing - 0.5)), glm::ivec3(0), g.dims - 1);
                const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((rest + h) / g.spacing - 0.5)), lo, g.dims - 1);
                const glm::ivec3 step = glm::max(glm::ivec3(1), (hi - lo + 1 + maxReadsPerAxis - 1) / maxReadsPerAxis);
                double vmin = m_centre[i], vmax = m_centre[i];
                for (int z = lo.z; z <= hi.z; z += step.z)
                    for (int y = lo.y; y <= hi.y; y += step.y)
                        for (int x = lo.x; x <= hi.x; x += step.x) {
                            const double v = volume.value(x, y, z);
                            vmin = std::min(vmin, v);
                            vmax = std::max(vmax, v);
                        }
                m_min[i] = float(vmin);
                m_max[i] = float(vmax);
            }
    });
}

double NodeMaterial::maxOpacity(const TransferFunction &tf, double lo, double hi)
{
    if (hi < lo)
        return 0.0;
    double best = std::max(double(tf.sample(lo).a), double(tf.sample(hi).a));
    for (const TfPoint &p : tf.points())
        if (p.value > lo && p.value < hi)
            best = std::max(best, p.opacity);
    return best;
}

bool NodeMaterial::isTissueValue(double value, const TransferFunction &tf, bool ctAir)
{
    if (ctAir && value < ctAirHu)
        return false;
    // A TF without points says nothing about what is empty: everything is tissue then.
    return tf.points().empty() || tf.sample(value).a >= visibleOpacity;
}

TissueClass NodeMaterial::classOfTissue(double stiffness)
{
    if (stiffness >= 0.99)
        return TissueClass::Bone;
    return stiffness >= 0.5 ? TissueClass::Stiff : TissueClass::Soft;
}

bool NodeMaterial::isCt(const Volume &volume)
{
    for (auto it = volume.metadata.cbegin(); it != volume.metadata.cend(); ++it)
        if (it.key().compare(QStringLiteral("modality"), Qt::CaseInsensitive) == 0)
            return it.value().trimmed().compare(QStringLiteral("CT"), Qt::CaseInsensitive) == 0;
    return false;
}

std::vector<std::uint8_t> NodeMaterial::solid(const TransferFunction &tf, bool ctAir) const
{
    std::vector<std::uint8_t> out(m_centre.size(), 0u);
    for (std::size_t i = 0; i < m_centre.size(); ++i)
        out[i] = isTissueValue(m_centre[i], tf, ctAir) ? 1u : 0u;
    return out;
}

std::vector<TissueClass> NodeMaterial::classify(const TransferFunction &tf, bool ctAir) const
{
    std::vector<TissueClass> out(m_centre.size(), TissueClass::Void);
    for (std::size_t i = 0; i < m_centre.size(); ++i) {
        if (isTissueValue(m_centre[i], tf, ctAir)) {
            out[i] = classOfTissue(tf.sampleStiffness(m_centre[i]));
            continue;
        }
        const double lo = ctAir ? std::max(double(m_min[i]), ctAirHu) : double(m_min[i]);
        if (lo <= m_max[i] && (tf.points().empty() || maxOpacity(tf, lo, m_max[i]) >= visibleOpacity))
            out[i] = TissueClass::Soft; // tissue in the cell, not at the node
    }
    return out;
}

} // namespace palpate
