// SPDX-License-Identifier: MIT
#include "core/raycast/chebyshevdistance.h"

#include <algorithm>

namespace palpate {

std::vector<std::uint8_t> chebyshevDistance(const std::vector<std::uint8_t> &marked, const glm::ivec3 &count)
{
    // Two raster passes over the 26-neighbourhood: exact for the chessboard metric.
    std::vector<std::uint8_t> d(marked.size());
    for (std::size_t i = 0; i < marked.size(); ++i)
        d[i] = marked[i] ? 0 : 255;
    auto index = [&](int x, int y, int z) { return std::size_t(x + std::int64_t(count.x) * (y + std::int64_t(count.y) * z)); };
    auto pass = [&](int sign) {
        const int z0 = sign > 0 ? 0 : count.z - 1, y0 = sign > 0 ? 0 : count.y - 1, x0 = sign > 0 ? 0 : count.x - 1;
        for (int z = z0; z >= 0 && z < count.z; z += sign)
            for (int y = y0; y >= 0 && y < count.y; y += sign)
                for (int x = x0; x >= 0 && x < count.x; x += sign) {
                    std::uint8_t &v = d[index(x, y, z)];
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
                                best = std::min(best, int(d[index(nx, ny, nz)]) + 1);
                            }
                    v = std::uint8_t(std::min(best, 255));
                }
    };
    pass(1);
    pass(-1);
    return d;
}

} // namespace palpate
