// SPDX-License-Identifier: MIT
#include "core/raycast/brickranges.h"

#include "core/raycast/chebyshevdistance.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace palpate {

glm::ivec3 BrickRanges::defaultBrickSize(const glm::ivec3 &dims)
{
    const int m = std::max({ dims.x, dims.y, dims.z });
    constexpr int per = 64; // bricks per axis at most (and 2..32 voxels per brick)
    return glm::ivec3(std::clamp((m + per - 1) / per, 2, 32));
}

BrickRanges BrickRanges::compute(const Volume &volume, const glm::ivec3 &brickSize)
{
    BrickRanges r;
    const glm::ivec3 n = volume.dims();
    r.brickSize = glm::max(brickSize, glm::ivec3(1));
    r.count = (n + r.brickSize - 1) / r.brickSize;
    r.lo.assign(std::size_t(r.brickCount()), std::numeric_limits<float>::infinity());
    r.hi.assign(std::size_t(r.brickCount()), -std::numeric_limits<float>::infinity());

    std::vector<int> slabs(std::size_t(r.count.z));
    std::iota(slabs.begin(), slabs.end(), 0);
    dispatchVoxelType(volume.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        const T *d = volume.dataAs<T>();
        QtConcurrent::blockingMap(slabs, [&](int bz) {
            const int z0 = std::max(0, bz * r.brickSize.z - 1);
            const int z1 = std::min(n.z - 1, (bz + 1) * r.brickSize.z);
            for (int by = 0; by < r.count.y; ++by) {
                const int y0 = std::max(0, by * r.brickSize.y - 1);
                const int y1 = std::min(n.y - 1, (by + 1) * r.brickSize.y);
                for (int bx = 0; bx < r.count.x; ++bx) {
                    const int x0 = std::max(0, bx * r.brickSize.x - 1);
                    const int x1 = std::min(n.x - 1, (bx + 1) * r.brickSize.x);
                    float lo = std::numeric_limits<float>::infinity();
                    float hi = -lo;
                    for (int z = z0; z <= z1; ++z)
                        for (int y = y0; y <= y1; ++y) {
                            const T *row = d + volume.linearIndex(0, y, z);
                            for (int x = x0; x <= x1; ++x) {
                                const float v = float(row[x]);
                                lo = std::min(lo, v); // NaN compares false and is ignored
                                hi = std::max(hi, v);
                            }
                        }
                    const std::size_t i = std::size_t(r.index(bx, by, bz));
                    r.lo[i] = lo;
                    r.hi[i] = hi;
                }
            }
        });
    });
    return r;
}

std::vector<std::uint8_t> BrickRanges::classify(const TfTable &table, const glm::ivec3 &dilation) const
{
    std::vector<std::uint8_t> occ(std::size_t(brickCount()), 0);
    for (std::size_t i = 0; i < occ.size(); ++i) {
        if (!(lo[i] <= hi[i])) { // all NaN: unknown, keep it
            occ[i] = 255;
            continue;
        }
        occ[i] = table.anyOpaque(table.coordinate(lo[i]), table.coordinate(hi[i])) ? 255 : 0;
    }
    // Separable max filter, one axis at a time.
    const glm::ivec3 rad = glm::max(dilation, glm::ivec3(0));
    for (int axis = 0; axis < 3; ++axis) {
        if (rad[axis] == 0)
            continue;
        std::vector<std::uint8_t> src = occ;
        for (int z = 0; z < count.z; ++z)
            for (int y = 0; y < count.y; ++y)
                for (int x = 0; x < count.x; ++x) {
                    glm::ivec3 p(x, y, z);
                    const int c = p[axis];
                    std::uint8_t m = 0;
                    for (int o = std::max(0, c - rad[axis]); o <= std::min(count[axis] - 1, c + rad[axis]) && !m; ++o) {
                        p[axis] = o;
                        m = src[std::size_t(index(p.x, p.y, p.z))];
                    }
                    occ[std::size_t(index(x, y, z))] = m;
                }
    }
    return occ;
}

std::vector<std::uint8_t> classifyRanges(
    const TfTable &table, const std::vector<float> &lo, const std::vector<float> &hi, BlendMode mode)
{
    std::vector<std::uint8_t> occ(lo.size(), 255);
    const double top = double(std::max(table.size() - 1, 0));
    for (std::size_t i = 0; i < occ.size(); ++i) {
        if (!(lo[i] <= hi[i])) // all NaN: unknown, keep it
            continue;
        const double a = table.coordinate(lo[i]);
        const double b = table.coordinate(hi[i]);
        switch (mode) {
        case BlendMode::Composite:
            occ[i] = table.anyOpaque(a, b) ? 255 : 0;
            break;
        case BlendMode::Maximum:
            occ[i] = table.anyOpaque(0.0, std::max(b, 0.0)) ? 255 : 0;
            break;
        case BlendMode::Minimum:
            occ[i] = table.anyOpaque(std::min(a, top), top) ? 255 : 0;
            break;
        case BlendMode::Average:
        case BlendMode::Isosurface:
            break;
        }
    }
    return occ;
}

std::vector<std::uint8_t> BrickRanges::emptyDistance(const std::vector<std::uint8_t> &occ) const
{
    return chebyshevDistance(occ, count);
}

} // namespace palpate
