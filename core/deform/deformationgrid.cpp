// SPDX-License-Identifier: MIT
#include "core/deform/deformationgrid.h"

#include <algorithm>
#include <cmath>

namespace palpate {

glm::ivec3 DeformationGrid::clampNodeCounts(const glm::ivec3 &nodes)
{
    return glm::clamp(nodes, glm::ivec3(minNodes), glm::ivec3(maxNodes));
}

glm::ivec3 DeformationGrid::nodeCountsFor(const VolumeGeometry &g, int target)
{
    const glm::dvec3 box = g.boxSizeMm();
    const double longest = std::max({ box.x, box.y, box.z });
    const int t = std::clamp(target, minNodes, maxNodes);
    if (!(longest > 0.0))
        return glm::ivec3(t);
    const double spacing = longest / double(t - 1);
    glm::ivec3 n;
    for (int a = 0; a < 3; ++a)
        n[a] = int(std::lround(box[a] / spacing)) + 1;
    return clampNodeCounts(n);
}

glm::dvec3 DeformationGrid::lpsFromBoxMm(const VolumeGeometry &g, const glm::dvec3 &boxMm)
{
    return g.origin + g.direction * (boxMm - 0.5 * g.spacing);
}

glm::dvec3 DeformationGrid::boxMmFromLps(const VolumeGeometry &g, const glm::dvec3 &lps)
{
    return glm::inverse(g.direction) * (lps - g.origin) + 0.5 * g.spacing;
}

glm::dvec3 DeformationGrid::boxVectorFromLps(const VolumeGeometry &g, const glm::dvec3 &v)
{
    return glm::inverse(g.direction) * v;
}

} // namespace palpate
