// SPDX-License-Identifier: MIT
#include "core/raycast/deformedoccupancy.h"

#include <algorithm>
#include <cmath>

namespace palpate {

std::vector<float> brickReachMm(const DisplacementField &field, const BrickRanges &ranges, const glm::dvec3 &brickMm)
{
    std::vector<float> reach(std::size_t(ranges.brickCount()), 0.0f);
    if (field.isEmpty())
        return reach;
    const glm::ivec3 n = field.nodes();
    const glm::dvec3 ns = field.nodeSpacingMm();
    std::vector<float> mag(std::size_t(field.nodeCount()));
    for (std::size_t i = 0; i < mag.size(); ++i)
        mag[i] = glm::length(field.values()[i]);
    const double globalMax = *std::max_element(mag.begin(), mag.end());
    if (globalMax <= 0.0)
        return reach;
    // Separable max filter over the nodes within R of each node.
    const glm::dvec3 r = (2.0 * globalMax + ns) / ns;
    for (int axis = 0; axis < 3; ++axis) {
        const int rad = int(std::ceil(r[axis]));
        const std::vector<float> src = mag;
        for (int c = 0; c < n.z; ++c)
            for (int b = 0; b < n.y; ++b)
                for (int a = 0; a < n.x; ++a) {
                    glm::ivec3 p(a, b, c);
                    const int centre = p[axis];
                    float m = 0.0f;
                    for (int o = std::max(0, centre - rad); o <= std::min(n[axis] - 1, centre + rad); ++o) {
                        p[axis] = o;
                        m = std::max(m, src[std::size_t(field.nodeIndex(p.x, p.y, p.z))]);
                    }
                    mag[std::size_t(field.nodeIndex(a, b, c))] = m;
                }
    }
    for (int z = 0; z < ranges.count.z; ++z)
        for (int y = 0; y < ranges.count.y; ++y)
            for (int x = 0; x < ranges.count.x; ++x) {
                const glm::dvec3 lo = glm::dvec3(x, y, z) * brickMm;
                const glm::dvec3 hi = lo + brickMm;
                const glm::ivec3 a = glm::clamp(glm::ivec3(glm::floor(lo / ns)), glm::ivec3(0), n - 1);
                const glm::ivec3 b = glm::clamp(glm::ivec3(glm::ceil(hi / ns)), glm::ivec3(0), n - 1);
                float m = 0.0f;
                for (int c = a.z; c <= b.z; ++c)
                    for (int bb = a.y; bb <= b.y; ++bb)
                        for (int aa = a.x; aa <= b.x; ++aa)
                            m = std::max(m, mag[std::size_t(field.nodeIndex(aa, bb, c))]);
                reach[std::size_t(ranges.index(x, y, z))] = m;
            }
    return reach;
}

std::vector<std::uint8_t> splatOccupancy(const BrickRanges &ranges, const std::vector<std::uint8_t> &rest,
                                         const std::vector<float> &reachMm, const glm::dvec3 &brickMm, const glm::dvec3 &slackMm)
{
    std::vector<std::uint8_t> out(rest.size(), 0);
    const glm::ivec3 n = ranges.count;
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const std::size_t i = std::size_t(ranges.index(x, y, z));
                if (!rest[i])
                    continue;
                // Tissue moves at most reach mm: mark the bricks that box overlaps (clamped into the grid, so a
                // ray outside the box, which looks up the nearest edge brick, still sees it).
                const glm::ivec3 r = glm::ivec3(glm::ceil(glm::max(glm::dvec3(reachMm[i]) - slackMm, 0.0) / brickMm));
                const glm::ivec3 lo = glm::clamp(glm::ivec3(x, y, z) - r, glm::ivec3(0), n - 1);
                const glm::ivec3 hi = glm::clamp(glm::ivec3(x, y, z) + r, glm::ivec3(0), n - 1);
                for (int c = lo.z; c <= hi.z; ++c)
                    for (int b = lo.y; b <= hi.y; ++b)
                        std::fill_n(out.begin() + ranges.index(lo.x, b, c), hi.x - lo.x + 1, std::uint8_t(255));
            }
    return out;
}

} // namespace palpate
