// SPDX-License-Identifier: MIT
#include "core/raycast/deformedresample.h"

#include "core/trilinear.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numeric>
#include <type_traits>
#include <vector>

namespace palpate {

VoxelBox VoxelBox::grown(int voxels, const glm::ivec3 &dims) const
{
    if (isEmpty())
        return *this;
    return { glm::max(lo - voxels, glm::ivec3(0)), glm::min(hi + voxels, dims - 1) };
}

VoxelBox DeformedResample::changedVoxels(const glm::vec3 &texMin, const glm::vec3 &texMax, const glm::ivec3 &dims)
{
    VoxelBox b;
    if (glm::any(glm::lessThan(texMax, texMin)))
        return b;
    for (int a = 0; a < 3; ++a) {
        // Voxel i's centre is at (i + 0.5) / n; the clamps also turn the +-1e30 of a border region into the border.
        const double n = double(dims[a]);
        const double lo = std::clamp(std::ceil(double(texMin[a]) * n - 0.5) - 1.0, 0.0, n - 1.0);
        const double hi = std::clamp(std::floor(double(texMax[a]) * n - 0.5) + 1.0, 0.0, n - 1.0);
        b.lo[a] = int(lo);
        b.hi[a] = int(hi);
    }
    return b;
}

VoxelBox DeformedResample::resampleBox(const VoxelBox &changed, const glm::ivec3 &dims, const glm::ivec3 &brickSize)
{
    if (changed.isEmpty())
        return changed;
    VoxelBox b = changed.grown(2, dims);
    const glm::ivec3 bs = glm::max(brickSize, glm::ivec3(1));
    for (int a = 0; a < 3; ++a) {
        // Brick k reads voxels k * bs - 1 .. (k + 1) * bs (BrickRanges); those that read `changed` lie between
        // the bricks of changed.lo - 1 and changed.hi + 1.
        const int first = std::max(0, changed.lo[a] - 1) / bs[a];
        const int last = std::min(dims[a] - 1, changed.hi[a] + 1) / bs[a];
        b.lo[a] = std::min(b.lo[a], std::max(0, first * bs[a] - 1));
        b.hi[a] = std::max(b.hi[a], std::min(dims[a] - 1, (last + 1) * bs[a]));
    }
    return b;
}

VolumePtr DeformedResample::resample(const Volume &rest, const DisplacementField &field, const VoxelBox &box,
    const VoxelBox &changed, int iterations)
{
    if (box.isEmpty() || !box.contains(changed))
        return nullptr;
    const VolumeGeometry &g = rest.geometry();
    VolumeGeometry bg = g;
    bg.dims = box.dims();
    bg.origin = g.origin + g.direction * (glm::dvec3(box.lo) * g.spacing);
    VolumePtr out = Volume::create(bg, rest.voxelType());
    if (!out)
        return nullptr;
    const glm::dvec3 boxMm = g.boxSizeMm();
    // The live shader's test, in texture units [0, 1] (insideBox): a hair of single-precision slack.
    const glm::dvec3 slack = 1e-5 * boxMm;
    field.inverseStart(); // solved here, not from the workers (it may run in parallel itself)
    std::atomic<bool> outside { false };
    std::vector<int> slices(std::size_t(bg.dims.z));
    std::iota(slices.begin(), slices.end(), box.lo.z);
    dispatchVoxelType(rest.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        const T *src = rest.dataAs<T>();
        T *dst = out->dataAs<T>();
        auto store = [](double v) {
            if constexpr (std::is_integral_v<T>) {
                const double r = std::nearbyint(v);
                return T(std::clamp(r, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
            } else {
                return T(v);
            }
        };
        QtConcurrent::blockingMap(slices, [&](int z) {
            for (int y = box.lo.y; y <= box.hi.y; ++y) {
                T *row = dst + out->linearIndex(0, y - box.lo.y, z - box.lo.z);
                for (int x = box.lo.x; x <= box.hi.x; ++x) {
                    const glm::ivec3 p(x, y, z);
                    if (glm::any(glm::lessThan(p, changed.lo)) || glm::any(glm::greaterThan(p, changed.hi))) {
                        row[x - box.lo.x] = src[rest.linearIndex(x, y, z)];
                        continue;
                    }
                    const glm::dvec3 ymm = (glm::dvec3(p) + 0.5) * g.spacing;
                    const glm::dvec3 xmm = field.inverse(ymm, iterations);
                    if (glm::any(glm::lessThan(xmm, -slack)) || glm::any(glm::greaterThan(xmm, boxMm + slack)))
                        outside.store(true, std::memory_order_relaxed);
                    row[x - box.lo.x] = store(trilinearClamped(src, g.dims, xmm / g.spacing - 0.5));
                }
            }
        });
    });
    if (outside.load())
        return nullptr;
    return out;
}

} // namespace palpate
