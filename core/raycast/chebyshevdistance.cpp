// SPDX-License-Identifier: MIT
#include "core/raycast/chebyshevdistance.h"

#include <algorithm>

namespace palpate {

std::vector<std::uint8_t> chebyshevDistance(const std::vector<std::uint8_t> &marked, const glm::ivec3 &count)
{
    // Two raster passes over the 26-neighbourhood: exact for the chessboard metric. On a grid padded by one cell
    // of 255 on every side, so no neighbour needs a bounds test.
    const glm::ivec3 p = count + 2;
    const std::int64_t sy = p.x, sz = std::int64_t(p.x) * p.y;
    std::vector<std::uint8_t> d(std::size_t(sz) * std::size_t(p.z), 255);
    auto padded = [&](int x, int y, int z) { return std::size_t((x + 1) + sy * (y + 1) + sz * (z + 1)); };
    std::size_t i = 0;
    for (int z = 0; z < count.z; ++z)
        for (int y = 0; y < count.y; ++y)
            for (int x = 0; x < count.x; ++x, ++i)
                if (marked[i])
                    d[padded(x, y, z)] = 0;
    // The 13 neighbours a forward raster pass has already visited; the backward pass uses their negatives.
    std::int64_t before[13];
    int n = 0;
    for (int dz = -1; dz <= 0; ++dz)
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (dz < 0 || dy < 0 || (dy == 0 && dx < 0))
                    before[n++] = dx + sy * dy + sz * dz;
    auto relax = [&](std::size_t at, int sign) {
        std::uint8_t &v = d[at];
        if (v == 0)
            return;
        int best = v;
        for (std::int64_t o : before)
            best = std::min(best, int(d[std::size_t(std::int64_t(at) + sign * o)]) + 1);
        v = std::uint8_t(std::min(best, 255));
    };
    for (int z = 0; z < count.z; ++z)
        for (int y = 0; y < count.y; ++y)
            for (int x = 0; x < count.x; ++x)
                relax(padded(x, y, z), 1);
    for (int z = count.z - 1; z >= 0; --z)
        for (int y = count.y - 1; y >= 0; --y)
            for (int x = count.x - 1; x >= 0; --x)
                relax(padded(x, y, z), -1);
    std::vector<std::uint8_t> out(marked.size());
    i = 0;
    for (int z = 0; z < count.z; ++z)
        for (int y = 0; y < count.y; ++y)
            for (int x = 0; x < count.x; ++x, ++i)
                out[i] = d[padded(x, y, z)];
    return out;
}

} // namespace palpate
