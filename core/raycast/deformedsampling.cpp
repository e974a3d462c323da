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
        const glm::dvec3 du
            = glm::dvec3(f.at(f.nodeIndex(hi.x, hi.y, hi.z))) - glm::dvec3(f.at(f.nodeIndex(lo.x, lo.y, lo.z)));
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

glm::mat3 sampleGradientCorrection(
    const DisplacementField &f, const std::vector<glm::mat3> &corr, const glm::dvec3 &boxMm)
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
using Flags = std::vector<std::uint8_t>;

std::size_t flatIndex(const glm::ivec3 &dims, int x, int y, int z)
{
    return std::size_t(x + std::int64_t(dims.x) * (y + std::int64_t(dims.y) * z));
}

// Along `axis`: out[i] = any of in[i * factor .. i * factor + factor - 1] (the last block may be partial).
// dims becomes the output's.
Flags anyInBlocks(const Flags &in, glm::ivec3 &dims, int axis, int factor)
{
    glm::ivec3 outDims = dims;
    outDims[axis] = (dims[axis] + factor - 1) / factor;
    Flags out(std::size_t(outDims.x) * std::size_t(outDims.y) * std::size_t(outDims.z), 0);
    const std::int64_t memory[3] = { 1, dims.x, std::int64_t(dims.x) * dims.y }; // input strides per axis
    std::size_t o = 0;
    for (int z = 0; z < outDims.z; ++z)
        for (int y = 0; y < outDims.y; ++y)
            for (int x = 0; x < outDims.x; ++x, ++o) {
                int c[3] = { x, y, z };
                const int first = c[axis] * factor;
                const int last = std::min(first + factor, dims[axis]);
                c[axis] = first;
                std::int64_t i = c[0] + memory[1] * c[1] + memory[2] * c[2];
                std::uint8_t v = 0;
                for (int k = first; k < last; ++k, i += memory[axis])
                    v |= in[std::size_t(i)];
                out[o] = v;
            }
    dims = outDims;
    return out;
}

// The cells with a flagged corner node, their bounds, and the march grid's distance field.
CellMarks marksFromNodes(const Flags &node, const glm::ivec3 &nodes, const DeformedCells &grid)
{
    const glm::ivec3 count = grid.count;
    CellMarks m;
    m.mask.assign(std::size_t(count.x) * std::size_t(count.y) * std::size_t(count.z), 0);
    // Cell (x, y, z) has the corner nodes (x..x+1, y..y+1, z..z+1); count = nodes - 1, so all exist.
    const std::int64_t sy = nodes.x, sz = std::int64_t(nodes.x) * nodes.y;
    const std::int64_t corner[8] = { 0, 1, sy, sy + 1, sz, sz + 1, sz + sy, sz + sy + 1 };
    glm::ivec3 lo(count), hi(-1);
    std::size_t o = 0;
    for (int z = 0; z < count.z; ++z)
        for (int y = 0; y < count.y; ++y)
            for (int x = 0; x < count.x; ++x, ++o) {
                const std::uint8_t *p = node.data() + flatIndex(nodes, x, y, z);
                std::uint8_t v = 0;
                for (std::int64_t c : corner)
                    v |= p[c];
                if (!v)
                    continue;
                m.mask[o] = 255;
                ++m.marked;
                lo = glm::min(lo, glm::ivec3(x, y, z));
                hi = glm::max(hi, glm::ivec3(x, y, z));
            }
    Flags blocks = m.mask;
    glm::ivec3 dims = count;
    for (int axis = 0; axis < 3; ++axis)
        if (grid.marchFactor[axis] > 1)
            blocks = anyInBlocks(blocks, dims, axis, grid.marchFactor[axis]);
    if (m.marked == 0) {
        m.distance.assign(blocks.size(), 255);
        return m;
    }
    // Exact within the marked blocks' bounds, which hold every marked block (and where the shader marches); the
    // blocks outside are unmarked, so 1 there is a true lower bound. The cost follows the stroke, not the grid.
    const glm::ivec3 bLo = lo / grid.marchFactor, bHi = hi / grid.marchFactor, sub = bHi - bLo + 1;
    Flags inside(std::size_t(sub.x) * std::size_t(sub.y) * std::size_t(sub.z));
    for (int z = 0; z < sub.z; ++z)
        for (int y = 0; y < sub.y; ++y)
            for (int x = 0; x < sub.x; ++x)
                inside[flatIndex(sub, x, y, z)] = blocks[flatIndex(grid.marchCount, bLo.x + x, bLo.y + y, bLo.z + z)];
    const Flags near = chebyshevDistance(inside, sub);
    m.distance.assign(blocks.size(), 1);
    for (int z = 0; z < sub.z; ++z)
        for (int y = 0; y < sub.y; ++y)
            for (int x = 0; x < sub.x; ++x)
                m.distance[flatIndex(grid.marchCount, bLo.x + x, bLo.y + y, bLo.z + z)] = near[flatIndex(sub, x, y, z)];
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
    d.marchFactor = DeformedCells::marchFactorFor(d.count);
    d.marchCount = DeformedCells::marchCountFor(d.count);
    Flags moving(std::size_t(f.nodeCount()), 0);
    for (std::size_t i = 0; i < moving.size(); ++i)
        moving[i] = f.values()[i] != glm::vec3(0.0f);
    // C at a node takes central differences over its six neighbours (gradientCorrectionAt).
    Flags shades = moving;
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                std::uint8_t &v = shades[flatIndex(n, a, b, c)];
                v = v || (a > 0 && moving[flatIndex(n, a - 1, b, c)])
                    || (a + 1 < n.x && moving[flatIndex(n, a + 1, b, c)])
                    || (b > 0 && moving[flatIndex(n, a, b - 1, c)])
                    || (b + 1 < n.y && moving[flatIndex(n, a, b + 1, c)])
                    || (c > 0 && moving[flatIndex(n, a, b, c - 1)])
                    || (c + 1 < n.z && moving[flatIndex(n, a, b, c + 1)]);
            }
    d.unshaded = marksFromNodes(moving, n, d);
    d.shaded = marksFromNodes(shades, n, d);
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

void rayGrowthMm(const glm::dvec3 &outwardLo, const glm::dvec3 &outwardHi, double maxMagnitudeMm, int iterations,
    double voxelMm, glm::dvec3 &growLo, glm::dvec3 &growHi)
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
