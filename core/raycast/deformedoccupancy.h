// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/brickranges.h"

#include <cstdint>
#include <vector>

namespace palpate {

// Empty-space skipping under deformation, as tight as the deformation is local and directed. A sample y in a
// deformed-space brick D reads the volume at X_k (DisplacementField::inverse): X_1 = y + s(y), X_i = y - u(X_{i-1}).
// So X_1 - y lies in R_1 = the per-component range of s over the cells touching D, and X_i - y in R_i = the range
// of -u over the cells touching D + R_{i-1}: D can show something only if a visible rest brick meets D + R_k
// (less the slack its border covers). Ranges, not a ball: a drag to +x makes D read from -x only. Where the field
// is zero R is zero and D is exactly its rest classification. Bricks on the grid's faces also answer for samples
// up to outsideMm beyond them (the occupancy lookup clamps to the edge bricks).
struct ReachBox
{
    glm::vec3 lo { 0.0f }; // mm, per component
    glm::vec3 hi { 0.0f };
    bool isZero() const { return lo == glm::vec3(0.0f) && hi == glm::vec3(0.0f); }
};

std::vector<ReachBox> brickReach(const DisplacementField &field, const BrickRanges &ranges, const glm::dvec3 &brickMm,
    int iterations, double outsideMm);
// slackMm: how far outside its brick a sample may fall and still be covered by the brick's range (its
// one-voxel border covers half a voxel), so sub-half-voxel motion marks nothing new.
std::vector<std::uint8_t> gatherOccupancy(const BrickRanges &ranges, const std::vector<std::uint8_t> &restOccupancy,
    const std::vector<ReachBox> &reach, const glm::dvec3 &brickMm, const glm::dvec3 &slackMm, double outsideMm);
// The projections' counterpart: the range [lo, hi] (data units) of every value a sample in deformed-space brick D can
// read, the union of the rest ranges of the bricks gatherOccupancy looks at for D (the same box, the same slack).
void gatherRanges(const BrickRanges &ranges, const std::vector<ReachBox> &reach, const glm::dvec3 &brickMm,
    const glm::dvec3 &slackMm, double outsideMm, std::vector<float> &lo, std::vector<float> &hi);

} // namespace palpate
