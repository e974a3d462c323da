// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/rendersettings.h"
#include "core/raycast/tftable.h"
#include "core/volume.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// Min/max of the voxels each brick's samples can touch, for TF-aware empty-space skipping. A sample anywhere in
// a brick's part of texture space interpolates voxels from one below to one above the brick, so the ranges
// include that border: a brick whose range maps to zero opacity cannot contribute, whatever the ray.
struct BrickRanges
{
    glm::ivec3 brickSize { 8 }; // voxels per brick along each axis
    glm::ivec3 count { 0 }; // bricks per axis
    std::vector<float> lo; // data units, brick x fastest
    std::vector<float> hi;

    std::int64_t brickCount() const { return std::int64_t(count.x) * count.y * count.z; }
    std::int64_t index(int x, int y, int z) const
    {
        return x + std::int64_t(count.x) * (y + std::int64_t(count.y) * z);
    }

    // Parallel over brick slabs (QtConcurrent); a 512^3 volume takes a fraction of a second.
    static BrickRanges compute(const Volume &volume, const glm::ivec3 &brickSize);
    // Small bricks skip tightly but cost more steps through empty space; this keeps the grid near 64 per axis.
    static glm::ivec3 defaultBrickSize(const glm::ivec3 &dims);

    // 255 where a brick may be visible under the table, 0 where it cannot; then dilated by `dilation` bricks
    // per axis (the deformation can pull tissue that far into an otherwise empty brick).
    std::vector<std::uint8_t> classify(const TfTable &table, const glm::ivec3 &dilation) const;

    // Chebyshev distance, in bricks, from each brick to the nearest occupied one (0 = occupied, capped at 255):
    // every brick within distance-1 of a brick is empty, so one lookup lets a ray leave that whole cube.
    std::vector<std::uint8_t> emptyDistance(const std::vector<std::uint8_t> &occupancy) const;
};

// What a projection can leave out whatever the ray has seen so far: 255 where a brick whose samples lie in
// [lo[i], hi[i]] (data units) may change the image, 0 where it cannot.
// - Maximum: no entry at or below hi has opacity. The ray's maximum then either comes from elsewhere, unchanged, or
//   lies at or below hi too, where the table shows nothing with or without the brick (the background).
// - Minimum: the mirror, no entry at or above lo has opacity.
// - Composite: no entry within [lo, hi] has opacity (BrickRanges::classify).
// - Average: every sample counts in the denominator, so no brick is empty under the table; 255 everywhere (the
//   renderer instead adds a constant brick's samples as one product: resources/shaders/blend_projection.glsl).
// - Isosurface: 255 everywhere.
std::vector<std::uint8_t> classifyRanges(
    const TfTable &table, const std::vector<float> &lo, const std::vector<float> &hi, BlendMode mode);

} // namespace palpate
