// SPDX-License-Identifier: MIT
#include "core/raycast/deformedsampling.h"

#include "core/raycast/chebyshevdistance.h"

#include <algorithm>
#include <cmath>

namespace palpate {

namespace {
constexpr double singularDeterminant = 1e-3; // |det J| below this: a fold; shade with the rest gradient

bool nodeMoves(const DisplacementField &f, int a, int b, int c)
{
    return f.at(f.nodeIndex(a, b, c)) != glm::vec3(0.0f);
}
} // namespace

glm::mat3 gradientCorrectionAt(const DisplacementField &f, int a, int b, int c)
{
    const glm::ivec3 n = f.nodes();
    const glm::ivec3 p(a, b, c);
    const glm::dvec3 ns = f.nodeSpacingMm();
    glm::dmat3 j(1.0); // j[axis] = d phi / d x_axis
    bool moves = nodeMoves(f, a, b, c);
    for (int axis = 0; axis < 3; ++axis) {
        glm::ivec3 lo = p, hi = p;
        lo[axis] = std::max(0, p[axis] - 1);
        hi[axis] = std::min(n[axis] - 1, p[axis] + 1);
        moves = moves || nodeMoves(f, lo.x, lo.y, lo.z) || nodeMoves(f, hi.x, hi.y, hi.z);
        const glm::dvec3 du = glm::dvec3(f.at(f.nodeIndex(hi.x, hi.y, hi.z))) - glm::dvec3(f.at(f.nodeIndex(lo.x, lo.y, lo.z)));
        j[axis] += du / (double(hi[axis] - lo[axis]) * ns[axis]);
    }
    if (!moves || std::abs(glm::determinant(j)) < singularDeterminant)
        return glm::mat3(0.0f);
    return glm::mat3(glm::inverse(glm::transpose(j)) - glm::dmat3(1.0));
}

std::vector<glm::mat3> gradientCorrections(const DisplacementField &f)
{
    std::vector<glm::mat3> out(std::size_t(f.nodeCount()), glm::mat3(0.0f));
    const glm::ivec3 n = f.nodes();
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a)
                out[std::size_t(f.nodeIndex(a, b, c))] = gradientCorrectionAt(f, a, b, c);
    return out;
}

glm::mat3 sampleGradientCorrection(const DisplacementField &f, const std::vector<glm::mat3> &corr, const glm::dvec3 &boxMm)
{
    if (f.isEmpty() || corr.size() != std::size_t(f.nodeCount()))
        return glm::mat3(0.0f);
    const glm::ivec3 n = f.nodes();
    const glm::dvec3 g = glm::clamp(boxMm / f.nodeSpacingMm(), glm::dvec3(0.0), glm::dvec3(n - 1));
    const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(g)), n - 2);
    const glm::dvec3 t = g - glm::dvec3(i0);
    glm::dmat3 m(0.0);
    for (int dz = 0; dz < 2; ++dz)
        for (int dy = 0; dy < 2; ++dy)
            for (int dx = 0; dx < 2; ++dx) {
                const double w = (dx ? t.x : 1.0 - t.x) * (dy ? t.y : 1.0 - t.y) * (dz ? t.z : 1.0 - t.z);
                m += glm::dmat3(corr[std::size_t(f.nodeIndex(i0.x + dx, i0.y + dy, i0.z + dz))]) * w;
            }
    return glm::mat3(m);
}

namespace {
// Cells with a flagged corner node, their distance field and bounds.
CellMarks marksFromNodes(const DisplacementField &f, const std::vector<std::uint8_t> &node, const glm::ivec3 &count)
{
    const glm::ivec3 n = f.nodes();
    CellMarks m;
    m.mask.assign(std::size_t(count.x) * std::size_t(count.y) * std::size_t(count.z), 0);
    glm::ivec3 lo(count), hi(-1);
    for (int z = 0; z < count.z; ++z)
        for (int y = 0; y < count.y; ++y)
            for (int x = 0; x < count.x; ++x) {
                bool any = false;
                for (int c = 0; c < 2 && !any; ++c)
                    for (int b = 0; b < 2 && !any; ++b)
                        for (int a = 0; a < 2 && !any; ++a)
                            any = node[std::size_t(f.nodeIndex(std::min(x + a, n.x - 1), std::min(y + b, n.y - 1), std::min(z + c, n.z - 1)))] != 0;
                if (!any)
                    continue;
                m.mask[std::size_t(x + std::int64_t(count.x) * (y + std::int64_t(count.y) * z))] = 255;
                ++m.marked;
                lo = glm::min(lo, glm::ivec3(x, y, z));
                hi = glm::max(hi, glm::ivec3(x, y, z));
            }
    m.distance = chebyshevDistance(m.mask, count);
    if (m.marked == 0)
        return m;
    const glm::vec3 c(count);
    for (int a = 0; a < 3; ++a) {
        m.boxMin[a] = lo[a] == 0 ? -1e30f : float(lo[a]) / c[a];
        m.boxMax[a] = hi[a] == count[a] - 1 ? 1e30f : float(hi[a] + 1) / c[a];
    }
    return m;
}
} // namespace

DeformedCells deformedCells(const DisplacementField &f)
{
    DeformedCells d;
    if (f.isEmpty())
        return d;
    const glm::ivec3 n = f.nodes();
    d.count = glm::max(n - 1, glm::ivec3(1));
    std::vector<std::uint8_t> moving(std::size_t(f.nodeCount()), 0);
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a)
                moving[std::size_t(f.nodeIndex(a, b, c))] = nodeMoves(f, a, b, c);
    // C at a node takes central differences over its six neighbours (gradientCorrectionAt).
    std::vector<std::uint8_t> shades(moving.size(), 0);
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                auto at = [&](int x, int y, int z) {
                    return moving[std::size_t(f.nodeIndex(std::clamp(x, 0, n.x - 1), std::clamp(y, 0, n.y - 1), std::clamp(z, 0, n.z - 1)))] != 0;
                };
                shades[std::size_t(f.nodeIndex(a, b, c))] = at(a, b, c) || at(a - 1, b, c) || at(a + 1, b, c) || at(a, b - 1, c) ||
                                                            at(a, b + 1, c) || at(a, b, c - 1) || at(a, b, c + 1);
            }
    d.unshaded = marksFromNodes(f, moving, d.count);
    d.shaded = marksFromNodes(f, shades, d.count);
    return d;
}

void outwardExtentMm(const DisplacementField &f, glm::dvec3 &lo, glm::dvec3 &hi)
{
    lo = hi = glm::dvec3(0.0);
    const glm::ivec3 n = f.nodes();
    const glm::dvec3 box = f.boxSizeMm();
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const glm::dvec3 y = f.nodeRestPosition(a, b, c) + glm::dvec3(f.at(f.nodeIndex(a, b, c)));
                lo = glm::max(lo, -y);
                hi = glm::max(hi, y - box);
            }
}

void rayGrowthMm(const glm::dvec3 &outwardLo, const glm::dvec3 &outwardHi, double maxMagnitudeMm, int iterations, double voxelMm,
                 glm::dvec3 &growLo, glm::dvec3 &growHi)
{
    if (maxMagnitudeMm <= 0.0) {
        growLo = growHi = glm::dvec3(0.0);
        return;
    }
    const double residual = maxMagnitudeMm / std::pow(2.0, std::max(1, iterations)) + voxelMm;
    auto grow = [&](const glm::dvec3 &out) {
        glm::dvec3 g;
        for (int a = 0; a < 3; ++a)
            g[a] = out[a] > 0.0 ? std::min(out[a] + residual, maxMagnitudeMm + voxelMm) : 0.0;
        return g;
    };
    growLo = grow(outwardLo);
    growHi = grow(outwardHi);
}

} // namespace palpate
