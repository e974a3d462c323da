// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/volume.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// A box of voxels, inclusive bounds; empty when any hi < lo.
struct VoxelBox
{
    glm::ivec3 lo { 0 };
    glm::ivec3 hi { -1 };

    bool isEmpty() const { return glm::any(glm::lessThan(hi, lo)); }
    glm::ivec3 dims() const { return isEmpty() ? glm::ivec3(0) : hi - lo + 1; }
    std::int64_t voxelCount() const
    {
        const glm::ivec3 d = dims();
        return std::int64_t(d.x) * d.y * d.z;
    }
    bool contains(const VoxelBox &o) const
    {
        return o.isEmpty() || (glm::all(glm::lessThanEqual(lo, o.lo)) && glm::all(glm::lessThanEqual(o.hi, hi)));
    }
    VoxelBox grown(int voxels, const glm::ivec3 &dims) const;
    bool operator==(const VoxelBox &) const = default;
};

// The deformed volume V'(y) = V(phi^-1(y)) resampled once at the voxel centres of the region the deformation
// changes, so that frames drawn while the field stays as it is sample it like an undeformed volume (Schulze et
// al. 2007 resample the affected sub-volume the same way): no inverse per sample, and empty-space skipping, the
// neighbour textures and every blend mode work on it unchanged. phi^-1 is DisplacementField::inverse with the
// renderer's iterations, so the values at the voxel centres are the deformed ray caster's; between them the
// frame interpolates V' instead of taking the inverse at each sample.
//
// The box covers, for a region D of voxels whose value can change (the unshaded CellMarks' bounds), every voxel
// whose value or neighbour (D grown by two) changes and the whole one-voxel-bordered window of every brick that
// reads D (BrickRanges), so each of those bricks' ranges comes from the box alone. Outside D, V' = V exactly.
class DeformedResample
{
public:
    // The voxels whose value can change: those whose centre lies within texMin/texMax (texture space; the unshaded
    // CellMarks' bounds, +-1e30 where they reach the border), and one more for rounding. Empty when none.
    static VoxelBox changedVoxels(const glm::vec3 &texMin, const glm::vec3 &texMax, const glm::ivec3 &dims);
    // What to resample for `changed`: it grown by two, out to the bordered windows of the bricks that read it.
    static VoxelBox resampleBox(const VoxelBox &changed, const glm::ivec3 &dims, const glm::ivec3 &brickSize);

    // V' over `box` as a volume of rest's type (integers rounded to nearest and clamped to the type), its geometry
    // the box's part of rest's; voxels outside `changed`, or in a field cell that cellMask (CellMarks::mask of the
    // unshaded marks, when given) leaves unmarked, are copied: there u = 0 and the inverse is y. Null when a rest
    // position falls outside the volume box (the deformed ray caster shows nothing there, which a value cannot
    // say): such a field is drawn with the inverse per sample. Parallel over slices unless `parallel` is false (a
    // caller that already runs on a worker thread).
    static VolumePtr resample(const Volume &rest, const DisplacementField &field, const VoxelBox &box,
        const VoxelBox &changed, int iterations, const std::vector<std::uint8_t> *cellMask = nullptr,
        bool parallel = true);
};

} // namespace palpate
