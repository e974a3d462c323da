// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// What the deformed ray caster (GL and CPU alike) needs of a DisplacementField beyond u itself.
//
// Shading: V'(y) = V(phi^-1(y)), so grad V'(y) = J(X)^-T grad V(X) with J = I + grad u. The renderers take the
// central differences of V at the rest position X (the undeformed gradient, two fetches from the neighbour
// textures) and correct them with G = g + C g, where C = J^-T - I is computed once per node from the field's
// central differences and interpolated trilinearly like u. C is zero wherever u is zero around a node, so a
// sample in undeformed tissue gets exactly the undeformed gradient.
//
// Locality: where the nodes of a sample's cell and their neighbours are all zero, u = 0 and C = 0 there, so
// X = y exactly and the sample equals the undeformed one. DeformedCells marks the other cells; the shader takes
// the inverse iterations only on the stretch of each ray between its first and last marked cell, found by
// marching a Chebyshev distance to the nearest marked cell (resources/shaders/raycast.frag).

// C at node (a, b, c); zero where the node and its six neighbours do not move; zero too where J is (near)
// singular, which ChainMail's limits keep from happening.
glm::mat3 gradientCorrectionAt(const DisplacementField &field, int a, int b, int c);
std::vector<glm::mat3> gradientCorrections(const DisplacementField &field);
// Trilinear between the nodes' C at a rest position (box mm), clamped like DisplacementField::sample.
glm::mat3 sampleGradientCorrection(
    const DisplacementField &field, const std::vector<glm::mat3> &corrections, const glm::dvec3 &boxMm);

// Cells (between nodes i and i + 1 per axis, x fastest) where a sample may differ from the undeformed one.
struct CellMarks
{
    std::vector<std::uint8_t> mask; // 255 where a sample may differ, else 0
    glm::vec3 boxMin { 0.0f }; // texture-space bounds of the marked cells; +-1e30 where they reach
    glm::vec3 boxMax { -1.0f }; // the border (the clamped field continues outside the box)
    std::int64_t marked = 0;
    // What the shader marches (resources/shaders/raycast.frag), within boxMin/Max, on DeformedCells' march grid:
    // each block's Chebyshev distance, in blocks, to the nearest block with a marked cell (chebyshevDistance),
    // exact within the marked blocks' bounds and 1 outside them (a lower bound: they hold no marked cell); 255
    // everywhere when nothing is marked.
    std::vector<std::uint8_t> distance;

    double markedFraction() const { return mask.empty() ? 0.0 : double(marked) / double(mask.size()); }
};

// A sample's value depends on u and s at its cell's eight corner nodes (s = 0 wherever u = 0: InverseStart
// solves such a node from X = y, where it already holds), its shading also on C there, which takes each corner's
// six neighbours: `unshaded` marks the cells with a moving corner, `shaded` those with a corner that moves or
// has a moving neighbour.
struct DeformedCells
{
    static constexpr int marchCells = 32; // the march grid's most blocks per axis

    glm::ivec3 count { 0 }; // cells per axis: nodes - 1
    // The march grid: blocks of marchFactor cells (the last ones per axis may be partial), at most marchCells per
    // axis, so the distance fields stay cheap to recompute on every drag step whatever the grid.
    glm::ivec3 marchFactor { 1 };
    glm::ivec3 marchCount { 0 };
    CellMarks unshaded;
    CellMarks shaded;

    static glm::ivec3 marchFactorFor(const glm::ivec3 &cells)
    {
        return glm::max((cells + marchCells - 1) / marchCells, glm::ivec3(1));
    }
    static glm::ivec3 marchCountFor(const glm::ivec3 &cells)
    {
        const glm::ivec3 f = marchFactorFor(cells);
        return (cells + f - 1) / f;
    }

    std::int64_t index(int x, int y, int z) const
    {
        return x + std::int64_t(count.x) * (y + std::int64_t(count.y) * z);
    }
    const CellMarks &marks(bool shading) const { return shading ? shaded : unshaded; }
};

DeformedCells deformedCells(const DisplacementField &field);

// How far tissue can be carried out of the box through each face (mm, >= 0; low and high side per axis):
// phi is trilinear per cell, so the deformed box lies within the bounds of phi(nodes). Growing the ray bounds
// only by this (instead of max |u| on every side) keeps rays from marching through empty margins.
void outwardExtentMm(const DisplacementField &field, glm::dvec3 &lo, glm::dvec3 &hi);
// The ray bounds' growth: the outward extent plus the inverse's residual, at most max|u| / 2^iterations for a
// field whose node differences stay within half a spacing (ChainMail's limits), plus a voxel; zero where
// nothing moves out.
void rayGrowthMm(const glm::dvec3 &outwardLo, const glm::dvec3 &outwardHi, double maxMagnitudeMm, int iterations,
    double voxelMm, glm::dvec3 &growLo, glm::dvec3 &growHi);

} // namespace palpate
