// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace palpate {

// Where a voxel grid sits in LPS patient space: voxel index i is at origin + direction * (i * spacing).
// Texture coordinate t in [0,1]^3 has voxel centre i at (i + 0.5) / dims (DESIGN.md, "Coordinates").
struct VolumeGeometry
{
    glm::ivec3 dims { 0 };
    glm::dvec3 spacing { 1.0 };
    glm::dvec3 origin { 0.0 };
    glm::dmat3 direction { 1.0 }; // columns: the LPS direction of the i, j and k axes

    std::int64_t voxelCount() const;
    bool isValid() const; // positive dims and spacing, an orthonormal-ish direction

    glm::dvec3 indexToPhysical(const glm::dvec3 &index) const;
    glm::dvec3 physicalToIndex(const glm::dvec3 &lps) const;
    glm::dvec3 indexToTexture(const glm::dvec3 &index) const;
    glm::dvec3 textureToIndex(const glm::dvec3 &tex) const;

    // The volume box in its own axes, in mm: voxel centres span [0, (dims-1)*spacing], the box spans one more
    // half voxel each side so that texture coordinates [0,1] cover it.
    glm::dvec3 boxSizeMm() const;
    double minSpacing() const;

    bool sameGrid(const VolumeGeometry &other, double toleranceMm = 1e-4) const;
};

} // namespace palpate
