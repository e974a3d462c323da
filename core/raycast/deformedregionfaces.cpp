// SPDX-License-Identifier: MIT
#include "core/raycast/deformedregionfaces.h"

#include <algorithm>

namespace palpate {

std::vector<glm::vec3> deformedRegionFaces(const DeformedCells &cells, const CellMarks &marks,
    const glm::vec3 &boundsMin, const glm::vec3 &boundsMax, float grow)
{
    std::vector<glm::vec3> out;
    const glm::ivec3 mc = cells.marchCount;
    if (marks.marked == 0 || marks.distance.size() != std::size_t(std::int64_t(mc.x) * mc.y * mc.z))
        return out;
    auto holdsMarked = [&](const glm::ivec3 &j) {
        if (glm::any(glm::lessThan(j, glm::ivec3(0))) || glm::any(glm::greaterThanEqual(j, mc)))
            return false;
        return marks.distance[std::size_t(j.x + std::int64_t(mc.x) * (j.y + std::int64_t(mc.y) * j.z))] == 0;
    };
    const glm::vec3 cellCount(cells.count);
    for (int z = 0; z < mc.z; ++z)
        for (int y = 0; y < mc.y; ++y)
            for (int x = 0; x < mc.x; ++x) {
                const glm::ivec3 j(x, y, z);
                if (!holdsMarked(j))
                    continue;
                glm::vec3 lo = glm::vec3(j * cells.marchFactor) / cellCount;
                glm::vec3 hi = glm::vec3(glm::min((j + 1) * cells.marchFactor, cells.count)) / cellCount;
                for (int a = 0; a < 3; ++a) {
                    if (j[a] == 0)
                        lo[a] = std::min(lo[a], boundsMin[a]);
                    if (j[a] == mc[a] - 1)
                        hi[a] = std::max(hi[a], boundsMax[a]);
                }
                lo -= grow;
                hi += grow;
                for (int a = 0; a < 3; ++a)
                    for (int side = 0; side < 2; ++side) {
                        glm::ivec3 n = j;
                        n[a] += side ? 1 : -1;
                        if (holdsMarked(n))
                            continue;
                        const int u = (a + 1) % 3;
                        const int v = (a + 2) % 3;
                        glm::vec3 c[4];
                        for (int q = 0; q < 4; ++q) {
                            c[q][a] = side ? hi[a] : lo[a];
                            c[q][u] = (q & 1) ? hi[u] : lo[u];
                            c[q][v] = (q & 2) ? hi[v] : lo[v];
                        }
                        out.insert(out.end(), { c[0], c[1], c[3], c[0], c[3], c[2] });
                    }
            }
    return out;
}

} // namespace palpate
