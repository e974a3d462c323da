// SPDX-License-Identifier: MIT
#pragma once

#include <cstdint>
#include <vector>

namespace palpate {

// Voxel counts over [lo, hi] in equal bins, in data units.
struct Histogram
{
    double lo = 0.0;
    double hi = 1.0;
    std::vector<std::uint64_t> counts;

    std::uint64_t total() const;
    double binWidth() const;
    double binCentre(int bin) const;
    // The value below which `fraction` (0..1) of the voxels lie, interpolated within a bin.
    double percentile(double fraction) const;
};

} // namespace palpate
