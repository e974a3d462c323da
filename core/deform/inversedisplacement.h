// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/volumegeometry.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// The inverse displacement d(y) = phi^-1(y) - y on a regular grid over the volume box, in LPS mm: ITK's
// resampling convention (a displacement field transform T(y) = y + d(y) maps each point of the deformed,
// "fixed" image to where it came from in the volume, the "moving" image), as 3D Slicer reads it too.
// Sample i sits at the cell centre (i + 0.5) * boxSize / dims in box mm, so with dims = the volume's dims the
// samples are the voxel centres and the grid is the volume's own.
struct InverseDisplacement
{
    glm::ivec3 dims { 0 };
    glm::dvec3 spacing { 1.0 }; // mm
    glm::dvec3 origin { 0.0 }; // LPS of sample 0
    glm::dmat3 direction { 1.0 }; // columns: LPS direction of the grid axes (the volume's)
    std::vector<glm::vec3> d; // LPS mm, x fastest

    std::int64_t sampleCount() const { return std::int64_t(dims.x) * dims.y * dims.z; }

    // The volume's dims, halved along the longest axes until the grid holds at most maxSamples.
    static glm::ivec3 defaultDims(const VolumeGeometry &volume, std::int64_t maxSamples = 256 * 256 * 256);

    // Inverts by the fixed-point iteration X <- y - u(X) until it moves less than toleranceMm (at most
    // maxIterations), in parallel over slices.
    static InverseDisplacement compute(const DisplacementField &field, const VolumeGeometry &volume,
        const glm::ivec3 &dims, int maxIterations = 60, double toleranceMm = 1e-5);
};

} // namespace palpate
