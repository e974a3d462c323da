// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <cstdint>

namespace palpate {

// Trilinear interpolation of a scalar voxel grid (x fastest, dims n) at a continuous voxel index, clamped to the
// border voxels: the one definition that Volume::sampleLinear and the slice resampler's pixel loop share.
template<typename T> inline double trilinearClamped(const T *d, const glm::ivec3 &n, const glm::dvec3 &index)
{
    const glm::dvec3 p = glm::clamp(index, glm::dvec3(0.0), glm::dvec3(n - 1));
    const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(p)), n - 1);
    const glm::ivec3 i1 = glm::min(i0 + 1, n - 1);
    const glm::dvec3 f = p - glm::dvec3(i0);
    const std::int64_t sy = n.x, sz = std::int64_t(n.x) * n.y;
    auto at = [&](int x, int y, int z) { return double(d[x + sy * y + sz * z]); };
    const double c00 = at(i0.x, i0.y, i0.z) * (1 - f.x) + at(i1.x, i0.y, i0.z) * f.x;
    const double c10 = at(i0.x, i1.y, i0.z) * (1 - f.x) + at(i1.x, i1.y, i0.z) * f.x;
    const double c01 = at(i0.x, i0.y, i1.z) * (1 - f.x) + at(i1.x, i0.y, i1.z) * f.x;
    const double c11 = at(i0.x, i1.y, i1.z) * (1 - f.x) + at(i1.x, i1.y, i1.z) * f.x;
    const double c0 = c00 * (1 - f.y) + c10 * f.y;
    const double c1 = c01 * (1 - f.y) + c11 * f.y;
    return c0 * (1 - f.z) + c1 * f.z;
}

} // namespace palpate
