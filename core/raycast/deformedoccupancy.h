// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/brickranges.h"

#include <cstdint>
#include <vector>

namespace palpate {

// Empty-space skipping under deformation, as tight as the deformation is local. Each brick gets a reach: the
// largest |u| of the nodes near it (within 2 * max|u| + one node spacing, which covers every iterate of
// X <- y - u(X) the shader can visit). A visible rest brick then marks every brick within its reach, so a
// deformed-space brick left unmarked cannot show anything; where the field is zero nothing grows.
std::vector<float> brickReachMm(const DisplacementField &field, const BrickRanges &ranges, const glm::dvec3 &brickMm);
// slackMm: how far outside its brick a sample may fall and still be covered by the brick's range (its
// one-voxel border covers half a voxel), so sub-half-voxel motion marks nothing new.
std::vector<std::uint8_t> splatOccupancy(const BrickRanges &ranges, const std::vector<std::uint8_t> &restOccupancy,
                                         const std::vector<float> &reachMm, const glm::dvec3 &brickMm, const glm::dvec3 &slackMm);

} // namespace palpate
