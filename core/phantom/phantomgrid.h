// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <functional>

namespace palpate {

// A cube of n³ voxels spanning `boxMm` with its centre at the LPS origin and identity direction. Voxel i has
// the normalised phantom coordinate u = (i + 0.5) / n · 2 − 1 ∈ (−1, 1), i.e. u · boxMm / 2 in mm.
VolumeGeometry centredCubeGeometry(int n, double boxMm);
inline double phantomCoordinate(int i, int n)
{
    return (double(i) + 0.5) / double(n) * 2.0 - 1.0;
}

// Runs body(k) for every k in [0, depth) on the global thread pool: phantoms fill one z slice per task.
void parallelForSlices(int depth, const std::function<void(int k)> &body);

// Allocates an n³ phantom volume, or null with *error set (n out of [1, 1024], out of memory).
VolumePtr createPhantomVolume(int n, double boxMm, VoxelType type, QString *error);

} // namespace palpate
