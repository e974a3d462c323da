// SPDX-License-Identifier: MIT
#include "core/deform/inversedisplacement.h"

#include "core/deform/deformationgrid.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <numeric>

namespace palpate {

glm::ivec3 InverseDisplacement::defaultDims(const VolumeGeometry &volume, std::int64_t maxSamples)
{
    glm::ivec3 d = glm::max(volume.dims, glm::ivec3(1));
    while (std::int64_t(d.x) * d.y * d.z > std::max<std::int64_t>(maxSamples, 1)) {
        const int a = d.x >= d.y && d.x >= d.z ? 0 : (d.y >= d.z ? 1 : 2);
        d[a] = std::max(1, (d[a] + 1) / 2);
    }
    return d;
}

InverseDisplacement InverseDisplacement::compute(const DisplacementField &field, const VolumeGeometry &volume,
    const glm::ivec3 &dims, int maxIterations, double toleranceMm)
{
    InverseDisplacement out;
    out.dims = glm::max(dims, glm::ivec3(1));
    const glm::dvec3 box = volume.boxSizeMm();
    out.spacing = box / glm::dvec3(out.dims);
    out.direction = volume.direction;
    out.origin = DeformationGrid::lpsFromBoxMm(volume, 0.5 * out.spacing);
    out.d.assign(std::size_t(out.sampleCount()), glm::vec3(0.0f));
    std::vector<int> slices(std::size_t(out.dims.z));
    std::iota(slices.begin(), slices.end(), 0);
    QtConcurrent::blockingMap(slices, [&](int z) {
        for (int y = 0; y < out.dims.y; ++y)
            for (int x = 0; x < out.dims.x; ++x) {
                const glm::dvec3 p = (glm::dvec3(x, y, z) + 0.5) * out.spacing;
                glm::dvec3 X = p;
                for (int i = 0; i < maxIterations; ++i) {
                    const glm::dvec3 next = p - field.sample(X);
                    const double step = glm::length(next - X);
                    X = next;
                    if (step < toleranceMm)
                        break;
                }
                const std::size_t idx = std::size_t(x)
                    + std::size_t(out.dims.x) * (std::size_t(y) + std::size_t(out.dims.y) * std::size_t(z));
                out.d[idx] = glm::vec3(DeformationGrid::lpsVectorFromBox(volume, X - p));
            }
    });
    return out;
}

} // namespace palpate
