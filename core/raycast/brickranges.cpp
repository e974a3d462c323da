// SPDX-License-Identifier: MIT
#include "core/raycast/brickranges.h"

#include <QtConcurrent/QtConcurrentMap>
#include <QtGlobal>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace palpate {

glm::ivec3 BrickRanges::defaultBrickSize(const glm::ivec3 &dims)
{
    const int m = std::max({dims.x, dims.y, dims.z});
    static const int per = qEnvironmentVariableIntValue("PALPATE_BRICKS_PER_AXIS") > 0 ? qEnvironmentVariableIntValue("PALPATE_BRICKS_PER_AXIS") : 64;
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

std::vector<std::uint8_t> BrickRanges::emptyDistance(const std::vector<std::uint8_t> &occ) const
{
    // Two raster passes over the 26-neighbourhood: exact for the chessboard metric.
    std::vector<std::uint8_t> d(occ.size());
    for (std::size_t i = 0; i < occ.size(); ++i)
        d[i] = occ[i] ? 0 : 255;
    auto pass = [&](int sign) {
        const int z0 = sign > 0 ? 0 : count.z - 1, y0 = sign > 0 ? 0 : count.y - 1, x0 = sign > 0 ? 0 : count.x - 1;
        for (int z = z0; z >= 0 && z < count.z; z += sign)
            for (int y = y0; y >= 0 && y < count.y; y += sign)
                for (int x = x0; x >= 0 && x < count.x; x += sign) {
                    std::uint8_t &v = d[std::size_t(index(x, y, z))];
                    if (v == 0)
                        continue;
                    int best = v;
                    for (int dz = -1; dz <= 0; ++dz)
                        for (int dy = -1; dy <= 1; ++dy)
                            for (int dx = -1; dx <= 1; ++dx) {
                                // The 13 neighbours already visited in this pass's raster order.
                                if (dz == 0 && (dy > 0 || (dy == 0 && dx >= 0)))
                                    continue;
                                const int nx = x + sign * dx, ny = y + sign * dy, nz = z + sign * dz;
                                if (nx < 0 || ny < 0 || nz < 0 || nx >= count.x || ny >= count.y || nz >= count.z)
                                    continue;
                                best = std::min(best, int(d[std::size_t(index(nx, ny, nz))]) + 1);
                            }
                    v = std::uint8_t(std::min(best, 255));
                }
    };
    pass(1);
    pass(-1);
    return d;
}

} // namespace palpate
