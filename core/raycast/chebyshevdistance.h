// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// Chebyshev (chessboard) distance, in grid cells, from each cell of a count.x * count.y * count.z grid (x fastest)
// to the nearest cell where `marked` is non-zero: 0 on marked cells, capped at 255 (also where nothing is
// marked). Every cell within distance - 1 of a cell is unmarked, so a ray can leave that whole cube in one step:
// empty-space skipping (BrickRanges::emptyDistance) and the deformed span of a ray (DeformedCells) march on it.
std::vector<std::uint8_t> chebyshevDistance(const std::vector<std::uint8_t> &marked, const glm::ivec3 &count);

} // namespace palpate
