// SPDX-License-Identifier: MIT
#pragma once

#include "core/volumegeometry.h"

#include <glm/glm.hpp>

namespace palpate {

// How the deformation grid sits on a volume, and the conversions between the frames (DESIGN.md):
//  - box mm: along the volume's own axes, 0 at the box corner; voxel centre i is at (i + 0.5) * spacing;
//  - LPS mm: patient space, voxel i at origin + direction * (i * spacing);
//  - node (a,b,c) of an n-node axis is at box mm a / (n - 1) * boxSize.
class DeformationGrid
{
public:
    static constexpr int minNodes = 4;
    static constexpr int maxNodes = 128;
    // Nodes along the longest axis a newly opened volume's grid gets (Preferences can change it). 48: a head-sized
    // box gets nodes about 5 mm apart, fine enough that a push next to a box face dents and that thin bone resolves
    // as bone, and a long saturated drag still keeps the interaction latency goal here (README, "Palpation").
    static constexpr int defaultNodes = 48;

    // Per-axis node counts for a volume: the longest box axis gets `target` nodes and the others as many as
    // keep the node spacing closest to isotropic in mm, each clamped to [minNodes, maxNodes].
    static glm::ivec3 nodeCountsFor(const VolumeGeometry &g, int target);
    static glm::ivec3 clampNodeCounts(const glm::ivec3 &nodes);

    static glm::dvec3 boxMmFromIndex(const VolumeGeometry &g, const glm::dvec3 &index)
    {
        return (index + 0.5) * g.spacing;
    }
    static glm::dvec3 indexFromBoxMm(const VolumeGeometry &g, const glm::dvec3 &boxMm)
    {
        return boxMm / g.spacing - 0.5;
    }
    static glm::dvec3 lpsFromBoxMm(const VolumeGeometry &g, const glm::dvec3 &boxMm);
    static glm::dvec3 boxMmFromLps(const VolumeGeometry &g, const glm::dvec3 &lps);
    // Vectors (displacements): only the rotation applies.
    static glm::dvec3 lpsVectorFromBox(const VolumeGeometry &g, const glm::dvec3 &v) { return g.direction * v; }
    static glm::dvec3 boxVectorFromLps(const VolumeGeometry &g, const glm::dvec3 &v);
};

} // namespace palpate
