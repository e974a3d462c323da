// SPDX-License-Identifier: MIT
#include "core/raycast/deformedoccupancy.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>

namespace palpate {

namespace {

// Brick D's extent in box mm, grown outward on the grid's faces by outsideMm.
void brickExtent(const glm::ivec3 &b, const glm::ivec3 &count, const glm::dvec3 &brickMm, double outsideMm, glm::dvec3 &lo, glm::dvec3 &hi)
{
    lo = glm::dvec3(b) * brickMm;
    hi = lo + brickMm;
    for (int a = 0; a < 3; ++a) {
        if (b[a] == 0)
            lo[a] -= outsideMm;
        if (b[a] == count[a] - 1)
            hi[a] += outsideMm;
    }
}

} // namespace

std::vector<float> brickReachMm(const DisplacementField &field, const BrickRanges &ranges, const glm::dvec3 &brickMm, int iterations,
                                double outsideMm)
{
    std::vector<float> reach(std::size_t(ranges.brickCount()), 0.0f);
    if (field.isEmpty())
        return reach;
    const glm::ivec3 n = field.nodes();
    const glm::dvec3 ns = field.nodeSpacingMm();
    std::vector<float> mag(std::size_t(field.nodeCount()));
    for (std::size_t i = 0; i < mag.size(); ++i)
        mag[i] = glm::length(field.values()[i]);
    if (*std::max_element(mag.begin(), mag.end()) <= 0.0f)
        return reach;
    // A summed-volume table of the moved nodes: a brick whose node range holds none has reach 0 in O(1). A stroke
    // moves a part of the grid, so most bricks end here instead of scanning their nodes.
    const glm::ivec3 n1 = n + 1;
    std::vector<std::int32_t> moved(std::size_t(n1.x) * std::size_t(n1.y) * std::size_t(n1.z), 0);
    auto at = [&](int x, int y, int z) -> std::int32_t & { return moved[std::size_t(x + n1.x * (y + std::int64_t(n1.y) * z))]; };
    for (int z = 1; z <= n.z; ++z)
        for (int y = 1; y <= n.y; ++y)
            for (int x = 1; x <= n.x; ++x)
                at(x, y, z) = std::int32_t(mag[std::size_t(field.nodeIndex(x - 1, y - 1, z - 1))] > 0.0f) + at(x - 1, y, z) + at(x, y - 1, z)
                              + at(x, y, z - 1) - at(x - 1, y - 1, z) - at(x - 1, y, z - 1) - at(x, y - 1, z - 1) + at(x - 1, y - 1, z - 1);
    auto movedIn = [&](const glm::ivec3 &a, const glm::ivec3 &b) {
        const glm::ivec3 c = b + 1;
        return at(c.x, c.y, c.z) - at(a.x, c.y, c.z) - at(c.x, a.y, c.z) - at(c.x, c.y, a.z) + at(a.x, a.y, c.z) + at(a.x, c.y, a.z)
               + at(c.x, a.y, a.z) - at(a.x, a.y, a.z);
    };
    // The cells overlapping [lo, hi] (box mm) have their nodes in this range; max |u| over them.
    auto maxOver = [&](const glm::dvec3 &lo, const glm::dvec3 &hi) {
        const glm::ivec3 a = glm::clamp(glm::ivec3(glm::floor(lo / ns)), glm::ivec3(0), n - 1);
        const glm::ivec3 b = glm::clamp(glm::ivec3(glm::ceil(hi / ns)), glm::ivec3(0), n - 1);
        if (movedIn(a, b) == 0)
            return 0.0f;
        float m = 0.0f;
        for (int c = a.z; c <= b.z; ++c)
            for (int y = a.y; y <= b.y; ++y) {
                const float *row = mag.data() + field.nodeIndex(0, y, c);
                m = std::max(m, *std::max_element(row + a.x, row + b.x + 1));
            }
        return m;
    };
    const glm::ivec3 count = ranges.count;
    // Slices of bricks are independent (each writes its own entries): spread them over the cores.
    std::vector<int> slices(std::size_t(count.z));
    std::iota(slices.begin(), slices.end(), 0);
    QtConcurrent::blockingMap(slices, [&](int z) {
        for (int y = 0; y < count.y; ++y)
            for (int x = 0; x < count.x; ++x) {
                glm::dvec3 lo, hi;
                brickExtent(glm::ivec3(x, y, z), count, brickMm, outsideMm, lo, hi);
                float rho = maxOver(lo, hi);
                for (int i = 1; i < iterations && rho > 0.0f; ++i) {
                    const float next = maxOver(lo - double(rho), hi + double(rho));
                    if (next == rho)
                        break; // a fixed point: later iterates stay within it
                    rho = next;
                }
                reach[std::size_t(ranges.index(x, y, z))] = rho;
            }
    });
    return reach;
}

std::vector<std::uint8_t> gatherOccupancy(const BrickRanges &ranges, const std::vector<std::uint8_t> &rest, const std::vector<float> &reachMm,
                                          const glm::dvec3 &brickMm, const glm::dvec3 &slackMm, double outsideMm)
{
    const glm::ivec3 n = ranges.count;
    // Summed-volume table of the visible rest bricks: any visible brick in a box is one lookup.
    const glm::ivec3 s = n + 1;
    std::vector<std::int32_t> sat(std::size_t(s.x) * std::size_t(s.y) * std::size_t(s.z), 0);
    auto at = [&](int x, int y, int z) -> std::int32_t & { return sat[std::size_t(x + std::int64_t(s.x) * (y + std::int64_t(s.y) * z))]; };
    for (int z = 1; z <= n.z; ++z)
        for (int y = 1; y <= n.y; ++y)
            for (int x = 1; x <= n.x; ++x)
                at(x, y, z) = (rest[std::size_t(ranges.index(x - 1, y - 1, z - 1))] ? 1 : 0) + at(x - 1, y, z) + at(x, y - 1, z) + at(x, y, z - 1)
                    - at(x - 1, y - 1, z) - at(x - 1, y, z - 1) - at(x, y - 1, z - 1) + at(x - 1, y - 1, z - 1);
    auto visibleIn = [&](const glm::ivec3 &a, const glm::ivec3 &b) { // inclusive brick box
        const glm::ivec3 c = b + 1;
        return at(c.x, c.y, c.z) - at(a.x, c.y, c.z) - at(c.x, a.y, c.z) - at(c.x, c.y, a.z) + at(a.x, a.y, c.z) + at(a.x, c.y, a.z)
            + at(c.x, a.y, a.z) - at(a.x, a.y, a.z) > 0;
    };
    std::vector<std::uint8_t> out(rest.size(), 0);
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const std::size_t i = std::size_t(ranges.index(x, y, z));
                const glm::dvec3 r = glm::max(glm::dvec3(reachMm[i]) - slackMm, 0.0);
                if (r == glm::dvec3(0.0)) {
                    out[i] = rest[i];
                    continue;
                }
                glm::dvec3 lo, hi;
                brickExtent(glm::ivec3(x, y, z), n, brickMm, outsideMm, lo, hi);
                const glm::ivec3 a = glm::clamp(glm::ivec3(glm::floor((lo - r) / brickMm)), glm::ivec3(0), n - 1);
                const glm::ivec3 b = glm::clamp(glm::ivec3(glm::ceil((hi + r) / brickMm)) - 1, glm::ivec3(0), n - 1);
                out[i] = visibleIn(a, b) ? 255 : 0;
            }
    return out;
}

} // namespace palpate
