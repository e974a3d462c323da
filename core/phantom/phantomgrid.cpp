// SPDX-License-Identifier: MIT
#include "core/phantom/phantomgrid.h"

#include <QtConcurrent/QtConcurrentMap>

#include <numeric>
#include <vector>

namespace palpate {

VolumeGeometry centredCubeGeometry(int n, double boxMm)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(n);
    g.spacing = glm::dvec3(boxMm / double(n));
    g.origin = glm::dvec3(-0.5 * double(n - 1) * boxMm / double(n)); // voxel centres symmetric about 0
    return g;
}

void parallelForSlices(int depth, const std::function<void(int k)> &body)
{
    std::vector<int> slices(std::size_t(std::max(depth, 0)));
    std::iota(slices.begin(), slices.end(), 0);
    QtConcurrent::blockingMap(slices, [&body](int k) { body(k); });
}

VolumePtr createPhantomVolume(int n, double boxMm, VoxelType type, QString *error)
{
    if (n < 1 || n > 1024) {
        if (error)
            *error = QStringLiteral("phantom size %1 is outside 1…1024").arg(n);
        return nullptr;
    }
    return Volume::create(centredCubeGeometry(n, boxMm), type, error);
}

} // namespace palpate
