// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"

#include <glm/glm.hpp>

namespace palpate {

// The Jacobian of the deformation φ(X) = X + u(X) with u trilinear between nodes (DESIGN.md). det J ≤ 0 means
// the map folds over: tissue passes through itself and the fixed-point inverse the views use is no longer
// unique, so the slice views warn about it.
class Jacobian
{
public:
    // J = I + ∂u/∂X at a rest position (box mm), the exact derivative of the trilinear field in the cell that
    // holds X (one-sided at cell faces, clamped to the box like DisplacementField::sample). `u`, when given, gets
    // the displacement there from the same cell (for Newton steps: core/deform/inversestart.cpp).
    static glm::dmat3 at(const DisplacementField &field, const glm::dvec3 &restBoxMm, glm::dvec3 *u = nullptr);
    static double determinantAt(const DisplacementField &field, const glm::dvec3 &restBoxMm)
    {
        return glm::determinant(at(field, restBoxMm));
    }
    // The smallest det J over the eight corners of every cell (where a trilinear map's determinant is checked
    // by mesh-quality tools); 1 for an empty or zero field.
    static double minimumDeterminant(const DisplacementField &field);
};

} // namespace palpate
