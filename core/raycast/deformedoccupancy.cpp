// SPDX-License-Identifier: MIT
#include "core/raycast/deformedoccupancy.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <utility>

namespace palpate {

namespace {

// Brick D's extent in box mm, grown outward on the grid's faces by outsideMm.
void brickExtent(const glm::ivec3 &b, const glm::ivec3 &count, const glm::dvec3 &brickMm, double outsideMm,
    glm::dvec3 &lo, glm::dvec3 &hi)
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

// The bricks (an inclusive box) that the samples of deformed brick `b` can read, or nothing when they read only
// its own rest range. The samples of D read the volume within D + [lo, hi]; a brick's range covers up to slack
// beyond it, so the box shrinks by the slack on each side: motion under half a voxel reads nothing new.
std::optional<std::pair<glm::ivec3, glm::ivec3>> bricksRead(const glm::ivec3 &b, const glm::ivec3 &n,
    const ReachBox &reach, const glm::dvec3 &brickMm, const glm::dvec3 &slackMm, double outsideMm)
{
    const glm::dvec3 rLo = glm::dvec3(reach.lo) + slackMm;
    const glm::dvec3 rHi = glm::dvec3(reach.hi) - slackMm;
    if (glm::all(glm::greaterThanEqual(rLo, glm::dvec3(0.0))) && glm::all(glm::lessThanEqual(rHi, glm::dvec3(0.0))))
        return std::nullopt;
    glm::dvec3 lo, hi;
    brickExtent(b, n, brickMm, outsideMm, lo, hi);
    return std::pair { glm::clamp(glm::ivec3(glm::floor((lo + rLo) / brickMm)), glm::ivec3(0), n - 1),
        glm::clamp(glm::ivec3(glm::ceil((hi + rHi) / brickMm)) - 1, glm::ivec3(0), n - 1) };
}

} // namespace

namespace {
// Rounds of the reach's range iteration at most; it reaches its fixed point in a few for any real field.
constexpr int maxReachRounds = 64;
} // namespace

std::vector<ReachBox> brickReach(const DisplacementField &field, const BrickRanges &ranges, const glm::dvec3 &brickMm,
    int iterations, double outsideMm)
{
    std::vector<ReachBox> reach(std::size_t(ranges.brickCount()));
    if (field.isEmpty() || iterations < 1)
        return reach;
    const glm::ivec3 n = field.nodes();
    const glm::dvec3 ns = field.nodeSpacingMm();
    const std::vector<glm::vec3> &u = field.values();
    const std::vector<glm::vec3> &start = field.inverseStart();
    // A summed-volume table of the nodes where u or s is non-zero: a brick whose node range holds none has reach 0
    // in O(1). A stroke moves a part of the grid, so most bricks end here instead of scanning their nodes.
    const glm::ivec3 n1 = n + 1;
    std::vector<std::int32_t> moved(std::size_t(n1.x) * std::size_t(n1.y) * std::size_t(n1.z), 0);
    auto at = [&](int x, int y, int z) -> std::int32_t & {
        return moved[std::size_t(x + n1.x * (y + std::int64_t(n1.y) * z))];
    };
    bool any = false;
    for (int z = 1; z <= n.z; ++z)
        for (int y = 1; y <= n.y; ++y)
            for (int x = 1; x <= n.x; ++x) {
                const std::size_t i = std::size_t(field.nodeIndex(x - 1, y - 1, z - 1));
                const bool m = u[i] != glm::vec3(0.0f) || start[i] != glm::vec3(0.0f);
                any = any || m;
                at(x, y, z) = std::int32_t(m) + at(x - 1, y, z) + at(x, y - 1, z) + at(x, y, z - 1)
                    - at(x - 1, y - 1, z) - at(x - 1, y, z - 1) - at(x, y - 1, z - 1) + at(x - 1, y - 1, z - 1);
            }
    if (!any)
        return reach;
    auto movedIn = [&](const glm::ivec3 &a, const glm::ivec3 &b) {
        const glm::ivec3 c = b + 1;
        return at(c.x, c.y, c.z) - at(a.x, c.y, c.z) - at(c.x, a.y, c.z) - at(c.x, c.y, a.z) + at(a.x, a.y, c.z)
            + at(a.x, c.y, a.z) + at(c.x, a.y, a.z) - at(a.x, a.y, a.z);
    };
    // The per-component range of `sign * v` over the nodes of the cells overlapping [lo, hi] (box mm): trilinear
    // interpolation stays within it (positions beyond the grid clamp to its border nodes, which are in range).
    auto rangeOver = [&](const std::vector<glm::vec3> &v, float sign, const glm::dvec3 &lo, const glm::dvec3 &hi) {
        const glm::ivec3 a = glm::clamp(glm::ivec3(glm::floor(lo / ns)), glm::ivec3(0), n - 1);
        const glm::ivec3 b = glm::clamp(glm::ivec3(glm::ceil(hi / ns)), glm::ivec3(0), n - 1);
        ReachBox r;
        if (movedIn(a, b) == 0)
            return r;
        r.lo = glm::vec3(std::numeric_limits<float>::max());
        r.hi = glm::vec3(-std::numeric_limits<float>::max());
        for (int c = a.z; c <= b.z; ++c)
            for (int y = a.y; y <= b.y; ++y)
                for (std::int64_t i = field.nodeIndex(a.x, y, c), e = field.nodeIndex(b.x, y, c); i <= e; ++i) {
                    const glm::vec3 w = sign * v[std::size_t(i)];
                    r.lo = glm::min(r.lo, w);
                    r.hi = glm::max(r.hi, w);
                }
        return r;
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
                // X_1 - y = s(y) with y in D. The Newton steps that follow converge to phi^-1(y) = y - u(X*),
                // which lies in D + R for R the fixed point of R <- range(-u over D + R) grown from R_1, so the
                // reach is that fixed point whatever the iteration count (the loop stops where it is reached).
                ReachBox r = rangeOver(start, 1.0f, lo, hi);
                for (int i = 1; i < std::max(iterations, maxReachRounds) && !r.isZero(); ++i) {
                    const ReachBox next = rangeOver(u, -1.0f, lo + glm::dvec3(r.lo), hi + glm::dvec3(r.hi));
                    if (next.lo == r.lo && next.hi == r.hi)
                        break; // a fixed point: later iterates stay within it
                    r = next;
                }
                reach[std::size_t(ranges.index(x, y, z))] = r;
            }
    });
    return reach;
}

std::vector<std::uint8_t> gatherOccupancy(const BrickRanges &ranges, const std::vector<std::uint8_t> &rest,
    const std::vector<ReachBox> &reach, const glm::dvec3 &brickMm, const glm::dvec3 &slackMm, double outsideMm)
{
    const glm::ivec3 n = ranges.count;
    // Summed-volume table of the visible rest bricks: any visible brick in a box is one lookup.
    const glm::ivec3 s = n + 1;
    std::vector<std::int32_t> sat(std::size_t(s.x) * std::size_t(s.y) * std::size_t(s.z), 0);
    auto at = [&](int x, int y, int z) -> std::int32_t & {
        return sat[std::size_t(x + std::int64_t(s.x) * (y + std::int64_t(s.y) * z))];
    };
    for (int z = 1; z <= n.z; ++z)
        for (int y = 1; y <= n.y; ++y)
            for (int x = 1; x <= n.x; ++x)
                at(x, y, z) = (rest[std::size_t(ranges.index(x - 1, y - 1, z - 1))] ? 1 : 0) + at(x - 1, y, z)
                    + at(x, y - 1, z) + at(x, y, z - 1) - at(x - 1, y - 1, z) - at(x - 1, y, z - 1)
                    - at(x, y - 1, z - 1) + at(x - 1, y - 1, z - 1);
    auto visibleIn = [&](const glm::ivec3 &a, const glm::ivec3 &b) { // inclusive brick box
        const glm::ivec3 c = b + 1;
        return at(c.x, c.y, c.z) - at(a.x, c.y, c.z) - at(c.x, a.y, c.z) - at(c.x, c.y, a.z) + at(a.x, a.y, c.z)
            + at(a.x, c.y, a.z) + at(c.x, a.y, a.z) - at(a.x, a.y, a.z)
            > 0;
    };
    std::vector<std::uint8_t> out(rest.size(), 0);
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const std::size_t i = std::size_t(ranges.index(x, y, z));
                const auto read = bricksRead(glm::ivec3(x, y, z), n, reach[i], brickMm, slackMm, outsideMm);
                out[i] = !read ? rest[i] : visibleIn(read->first, read->second) ? 255 : 0;
            }
    return out;
}

void gatherRanges(const BrickRanges &ranges, const std::vector<ReachBox> &reach, const glm::dvec3 &brickMm,
    const glm::dvec3 &slackMm, double outsideMm, std::vector<float> &lo, std::vector<float> &hi)
{
    const glm::ivec3 n = ranges.count;
    lo = ranges.lo;
    hi = ranges.hi;
    std::vector<int> slices(std::size_t(n.z));
    std::iota(slices.begin(), slices.end(), 0);
    QtConcurrent::blockingMap(slices, [&](int z) {
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x) {
                const std::size_t i = std::size_t(ranges.index(x, y, z));
                const auto read = bricksRead(glm::ivec3(x, y, z), n, reach[i], brickMm, slackMm, outsideMm);
                if (!read)
                    continue; // its rest range
                const auto &[a, b] = *read;
                float l = std::numeric_limits<float>::infinity();
                float h = -l;
                bool unknown = false;
                for (int c = a.z; c <= b.z; ++c)
                    for (int bb = a.y; bb <= b.y; ++bb)
                        for (int aa = a.x; aa <= b.x; ++aa) {
                            const std::size_t j = std::size_t(ranges.index(aa, bb, c));
                            unknown = unknown || !(ranges.lo[j] <= ranges.hi[j]);
                            l = std::min(l, ranges.lo[j]);
                            h = std::max(h, ranges.hi[j]);
                        }
                // A brick of NaNs only is unknown (classifyRanges keeps it): so is every brick that reads it.
                lo[i] = unknown ? std::numeric_limits<float>::quiet_NaN() : l;
                hi[i] = unknown ? std::numeric_limits<float>::quiet_NaN() : h;
            }
    });
}

} // namespace palpate
