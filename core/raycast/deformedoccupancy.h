// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/brickranges.h"

#include <cstdint>
#include <vector>

namespace palpate {

// Empty-space skipping under deformation, as tight as the deformation is local. A sample y in a deformed-space
// brick D reads the volume at X_k = y - u(X_{k-1}); every iterate stays within rho_{k-1}(D) of y, where
// rho_0 = max |u| over the cells touching D and rho_i = max |u| over the cells within rho_{i-1} of D. So D can
// show something only if a visible rest brick lies within rho_{k-1}(D) (less the slack its border covers).
// Where the field is zero rho is zero and D is exactly its rest classification. Bricks on the grid's faces
// also answer for samples up to outsideMm beyond them (the occupancy lookup clamps to the edge bricks).
std::vector<float> brickReachMm(const DisplacementField &field, const BrickRanges &ranges, const glm::dvec3 &brickMm, int iterations,
                                double outsideMm);
// slackMm: how far outside its brick a sample may fall and still be covered by the brick's range (its
// one-voxel border covers half a voxel), so sub-half-voxel motion marks nothing new.
std::vector<std::uint8_t> gatherOccupancy(const BrickRanges &ranges, const std::vector<std::uint8_t> &restOccupancy,
                                          const std::vector<float> &reachMm, const glm::dvec3 &brickMm, const glm::dvec3 &slackMm,
                                          double outsideMm);

} // namespace palpate
