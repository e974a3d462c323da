// SPDX-License-Identifier: MIT
#include "core/raycast/deformedresample.h"

#include "core/deform/nodeinterpolation.h"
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
    const VoxelBox &changed, int iterations, const std::vector<std::uint8_t> *cellMask, bool parallel)
{
    if (box.isEmpty() || !box.contains(changed) || field.isEmpty())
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
    const glm::ivec3 cells = glm::max(field.nodes() - 1, glm::ivec3(1));
    if (cellMask && std::int64_t(cellMask->size()) != std::int64_t(cells.x) * cells.y * cells.z)
        cellMask = nullptr;
    const glm::dvec3 cellMm = field.nodeSpacingMm();
    // The inverse start is solved here, not from the workers (it may run in parallel itself), and read without the
    // field's lock per voxel.
    const std::vector<glm::vec3> &start = field.inverseStart();
    const NodeInterpolation interp(field.nodes(), field.nodeSpacingMm());
    // Newton converges quadratically from the start: once |phi(x) - y| is below this, x is within a few
    // ten-thousandths of a voxel of phi^-1(y) (ChainMail's limits keep J^-1 small), as the remaining steps of the
    // renderer's `iterations` would leave it.
    const double converged = 1e-4 * g.minSpacing();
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
                return T(
                    std::clamp(r, double(std::numeric_limits<T>::lowest()), double(std::numeric_limits<T>::max())));
            } else {
                return T(v);
            }
        };
        auto resampleVoxel = [&](int x, int y, int z) {
            const glm::dvec3 ymm = (glm::dvec3(x, y, z) + 0.5) * g.spacing;
            glm::dvec3 xmm = ymm + interp.at(start.data(), ymm);
            for (int i = 1; i < iterations; ++i) {
                xmm = interp.newtonStep(field.values().data(), ymm, xmm);
                // Done once phi(x) is within a hair of y: reading u costs less than another step.
                if (i + 1 < iterations && glm::length(xmm + interp.at(field.values().data(), xmm) - ymm) < converged)
                    break;
            }
            if (glm::any(glm::lessThan(xmm, -slack)) || glm::any(glm::greaterThan(xmm, boxMm + slack)))
                outside.store(true, std::memory_order_relaxed);
            return store(trilinearClamped(src, g.dims, xmm / g.spacing - 0.5));
        };
        // The field cell that holds a voxel centre, and the voxels whose centres a cell holds (half open, so each
        // voxel has one cell; a centre on a face between a marked and an unmarked cell reads only the face's nodes,
        // which do not move, so either cell gives V there).
        auto cellOf = [&](int i, int axis) {
            return std::clamp(int(std::floor((double(i) + 0.5) * g.spacing[axis] / cellMm[axis])), 0, cells[axis] - 1);
        };
        auto firstVoxelOf
            = [&](int c, int axis) { return int(std::ceil(double(c) * cellMm[axis] / g.spacing[axis] - 0.5)); };
        auto resampleSlice = [&](int z) {
            const bool zChanged = z >= changed.lo.z && z <= changed.hi.z;
            const int cz = cellOf(z, 2);
            for (int y = box.lo.y; y <= box.hi.y; ++y) {
                T *row = dst + out->linearIndex(0, y - box.lo.y, z - box.lo.z) - box.lo.x;
                const T *restRow = src + rest.linearIndex(0, y, z);
                std::copy(restRow + box.lo.x, restRow + box.hi.x + 1, row + box.lo.x);
                if (!zChanged || y < changed.lo.y || y > changed.hi.y)
                    continue;
                if (!cellMask) {
                    for (int x = changed.lo.x; x <= changed.hi.x; ++x)
                        row[x] = resampleVoxel(x, y, z);
                    continue;
                }
                const int cy = cellOf(y, 1);
                for (int cx = cellOf(changed.lo.x, 0); cx <= cellOf(changed.hi.x, 0); ++cx) {
                    if (!(*cellMask)[std::size_t(cx + std::int64_t(cells.x) * (cy + std::int64_t(cells.y) * cz))])
                        continue;
                    const int x0 = std::max(changed.lo.x, firstVoxelOf(cx, 0));
                    const int x1
                        = std::min(changed.hi.x, cx + 1 < cells.x ? firstVoxelOf(cx + 1, 0) - 1 : changed.hi.x);
                    for (int x = x0; x <= x1; ++x)
                        row[x] = resampleVoxel(x, y, z);
                }
            }
        };
        if (parallel)
            QtConcurrent::blockingMap(slices, resampleSlice);
        else
            std::for_each(slices.begin(), slices.end(), resampleSlice);
    });
    if (outside.load())
        return nullptr;
    return out;
}

} // namespace palpate
