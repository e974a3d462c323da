// SPDX-License-Identifier: MIT
#include "core/volumegeometry.h"

#include <algorithm>
#include <cmath>

namespace palpate {

std::int64_t VolumeGeometry::voxelCount() const
{
    return std::int64_t(dims.x) * std::int64_t(dims.y) * std::int64_t(dims.z);
}

bool VolumeGeometry::isValid() const
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
        return false;
    for (int a = 0; a < 3; ++a) {
        if (!(spacing[a] > 0.0) || !std::isfinite(spacing[a]) || !std::isfinite(origin[a]))
            return false;
    }
    return std::abs(glm::determinant(direction)) > 1e-6;
}

glm::dvec3 VolumeGeometry::indexToPhysical(const glm::dvec3 &index) const
{
    return origin + direction * (index * spacing);
}

glm::dvec3 VolumeGeometry::physicalToIndex(const glm::dvec3 &lps) const
{
    return (glm::inverse(direction) * (lps - origin)) / spacing;
}

glm::dvec3 VolumeGeometry::indexToTexture(const glm::dvec3 &index) const
{
    return (index + 0.5) / glm::dvec3(dims);
}

glm::dvec3 VolumeGeometry::textureToIndex(const glm::dvec3 &tex) const
{
    return tex * glm::dvec3(dims) - 0.5;
}

glm::dvec3 VolumeGeometry::boxSizeMm() const
{
    return glm::dvec3(dims) * spacing;
}

double VolumeGeometry::minSpacing() const
{
    return std::min({ spacing.x, spacing.y, spacing.z });
}

bool VolumeGeometry::sameGrid(const VolumeGeometry &other, double toleranceMm) const
{
    if (dims != other.dims)
        return false;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(spacing[a] - other.spacing[a]) > toleranceMm
            || std::abs(origin[a] - other.origin[a]) > toleranceMm)
            return false;
        for (int b = 0; b < 3; ++b) {
            if (std::abs(direction[a][b] - other.direction[a][b]) > 1e-6)
                return false;
        }
    }
    return true;
}

} // namespace palpate
