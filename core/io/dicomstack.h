// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <QStringList>

#include <array>
#include <vector>

namespace palpate {

// Where a stack of 2D images sits: the order along the slice normal, the spacing taken from the
// positions (never from SliceThickness) and the warnings a user needs when the stack is irregular.
struct DicomStack
{
    std::vector<int> order; // indices into the input, first slice first; duplicates at one position dropped
    glm::dvec3 origin { 0.0 };
    glm::dmat3 direction { 1.0 };
    double sliceSpacing = 1.0;
    QStringList warnings;
};

// positions: one ImagePositionPatient per image (LPS mm); orientation: the shared IOP; instanceNumbers break
// ties and order images without usable positions. fallbackSpacing is used when positions cannot give one.
DicomStack sortDicomStack(const std::vector<glm::dvec3> &positions, const std::array<double, 6> &orientation,
    const std::vector<int> &instanceNumbers, double fallbackSpacing);

} // namespace palpate
