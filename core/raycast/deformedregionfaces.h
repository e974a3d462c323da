// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/deformedsampling.h"

#include <glm/glm.hpp>

#include <vector>

namespace palpate {

// The surface of the deformed region as triangles (three vertices each, texture space): the faces of the march
// grid's blocks that hold a marked cell (CellMarks::distance 0) where the neighbouring block holds none. Every ray
// that meets a marked cell crosses one of them, so the renderer rasterizes them into a stencil and runs the
// deformed shader only where they cover (render/deformsplitpass.h); outside, a sample's cell is undeformed and
// the inverse is the identity.
//
// Blocks on the grid's border reach out to the ray bounds [boundsMin, boundsMax] along that axis, as the field
// clamps to its edge nodes beyond the box (CellMarks' +-1e30 bounds say the same). Each block grows by `grow`
// (texture units) on every side, so that rounding in the rasterizer cannot lose a ray that grazes an edge.
// Empty when nothing is marked.
std::vector<glm::vec3> deformedRegionFaces(const DeformedCells &cells, const CellMarks &marks,
    const glm::vec3 &boundsMin, const glm::vec3 &boundsMax, float grow);

} // namespace palpate
