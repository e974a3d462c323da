// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/volumegeometry.h"

#include <glm/glm.hpp>

namespace palpate {

// A distance ruler pinned to the tissue: its two ends are material points (rest positions, box mm), so the tissue
// carries it along when it deforms. The rest length is the tissue's own length and does not change with the
// deformation; the deformed length is what the views show now.
class Ruler
{
public:
    Ruler() = default;
    Ruler(const glm::dvec3 &restA, const glm::dvec3 &restB) : m_a(restA), m_b(restB), m_valid(true) { }

    bool isValid() const { return m_valid; }
    const glm::dvec3 &restA() const { return m_a; } // box mm
    const glm::dvec3 &restB() const { return m_b; }
    void setRestB(const glm::dvec3 &b) { m_b = b; }

    double restLengthMm() const { return glm::length(m_b - m_a); } // box mm and LPS differ by a rotation
    double deformedLengthMm(const DisplacementField *field) const
    {
        return glm::length(deformedB(field) - deformedA(field));
    }
    glm::dvec3 deformedA(const DisplacementField *field) const
    {
        return field && !field->isEmpty() ? field->forward(m_a) : m_a;
    }
    glm::dvec3 deformedB(const DisplacementField *field) const
    {
        return field && !field->isEmpty() ? field->forward(m_b) : m_b;
    }

private:
    glm::dvec3 m_a { 0.0 }, m_b { 0.0 };
    bool m_valid = false;
};

} // namespace palpate
