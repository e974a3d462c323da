// SPDX-License-Identifier: MIT
#pragma once

#include "core/voxeltype.h"

#include <glm/glm.hpp>

#include <cstdint>

namespace palpate {

// Everything needed to read a block of voxels from a file: what every header-based reader (DEN, Voreen .dat,
// detached NRRD) reduces its header to, and what the user gives for a headerless RAW file.
struct RawLayout
{
    glm::ivec3 dims { 0 };
    VoxelType type = VoxelType::UInt8; // the type of the loaded Volume
    // The file holds float64 samples (Open SciVis "float64", KCT DEN 8-byte); they are narrowed to float32 while
    // reading, a chunk at a time, because Volume has no float64 type. Requires type == Float32.
    bool float64Source = false;
    bool bigEndian = false;
    // Bytes before the voxels; -1 means "the voxels end at the end of the file" (NRRD's byte skip: -1).
    std::int64_t headerSkip = 0;
    glm::dvec3 spacing { 1.0 };
    glm::dvec3 origin { 0.0 };
    glm::dmat3 direction { 1.0 };

    std::size_t sampleBytes() const { return float64Source ? 8 : voxelTypeSize(type); }
    // Bytes of voxel data in the file, or -1 when the dims are not positive or the product overflows.
    std::int64_t dataBytes() const;
};

} // namespace palpate
