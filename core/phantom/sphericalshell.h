// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

namespace palpate {

// A hollow ball for deformation tests and demos: uint8, n³ voxels over a 128 mm cube centred at the origin.
// With r the distance from the centre over the half box (phantom coordinates):
//   r < 0.6: 40 (soft filling), 0.6 ≤ r ≤ 0.8: 200 (the shell), r > 0.8: 0 (air).
VolumePtr sphericalShell(int n = 128, QString *error = nullptr);
std::uint8_t sphericalShellValue(const glm::dvec3 &phantomPoint);

} // namespace palpate
