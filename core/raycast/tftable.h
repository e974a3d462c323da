// SPDX-License-Identifier: MIT
#pragma once

#include "core/tf/transferfunction.h"

#include <glm/glm.hpp>

#include <vector>

namespace palpate {

// A transfer function baked to a table over the data range [lo, hi], with the opacity already corrected for
// the sample distance: a' = 1 - (1 - a)^opacityExponent, opacityExponent = step / unit distance. The GL
// renderer uploads exactly these entries and filters them linearly; the CPU reference interpolates them the
// same way, so both classify identically.
struct TfTable
{
    double lo = 0.0;
    double hi = 1.0;
    double opacityExponent = 1.0;
    std::vector<glm::vec4> entries; // entry i at lo + i * (hi - lo) / (size - 1)

    int size() const { return int(entries.size()); }
    // Continuous table coordinate u in [0, size-1] of a data value (unclamped).
    double coordinate(double value) const;
    // Linear interpolation at u, clamped to the ends: what a GL_LINEAR, CLAMP_TO_EDGE 1D texture returns at
    // (u + 0.5) / size.
    glm::vec4 lookup(double u) const;
    // Whether any entry in [floor(u0), ceil(u1)] has non-zero opacity, via a prefix count: O(1) per query.
    bool anyOpaque(double u0, double u1) const;

    std::vector<int> opaquePrefix; // opaquePrefix[i] = entries below i with opacity > 0
};

TfTable bakeTfTable(const TransferFunction &tf, double lo, double hi, int size, double opacityExponent);

} // namespace palpate
