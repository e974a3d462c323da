// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/volume.h"

#include <glm/glm.hpp>

#include <QImage>
#include <QRect>

#include <optional>

namespace palpate {

// Where the pixels of a slice image lie: pixel (x, y)'s centre is at origin + x * right + y * down, LPS mm.
struct SliceFrame
{
    glm::dvec3 origin { 0.0 };
    glm::dvec3 right { 1.0, 0.0, 0.0 };
    glm::dvec3 down { 0.0, 1.0, 0.0 };
};

struct SliceStyle
{
    double window = 1.0;
    double level = 0.5;
    bool heatMap = false; // |u| of the tissue shown, over the grey image
    bool foldWarning = false; // det J ≤ 0 of φ at the tissue shown, in magenta
    double heatMaxMm = 0.0; // |u| that maps to full heat; <= 0: the field's largest
};

// Resamples the deformed volume V'(y) = V(φ⁻¹(y)) on a slice, on the CPU, with the shader's fixed-point
// inverse (DisplacementField::inverse with the same iteration count). Where φ is the identity around y
// (outside the cells touching a moved node) the inverse is y itself, so those pixels skip it: bit-identical
// to running it, and a grab costs only the pixels near it.
class SliceResampler
{
public:
    SliceResampler(const Volume &volume, const DisplacementField *field, int inverseIterations);

    // Fills `rect` of `image` (Format_ARGB32, the size the frame describes); rows run in parallel.
    // inverseStep > 1 (while the user drags): the inverse once per inverseStep² pixels of moved tissue, its
    // offset reused across the block; 1: the exact function at every pixel.
    void render(
        QImage &image, const QRect &rect, const SliceFrame &frame, const SliceStyle &style, int inverseStep = 1) const;

    // The tissue's rest position for a displayed position, both LPS mm.
    glm::dvec3 restPosition(const glm::dvec3 &deformedLps) const;
    glm::dvec3 deformedPosition(const glm::dvec3 &restLps) const; // φ
    // V'(y) interpolated as drawn; nullopt outside the volume box.
    std::optional<double> deformedValue(const glm::dvec3 &deformedLps) const;

    // The node box holding every non-zero node (hi.x < 0: none) and the largest |u|, cached per field revision
    // (revisions are unique across fields).
    struct Support
    {
        glm::ivec3 lo { 0 }, hi { -1 };
        double maxLength = 0.0;
    };
    static Support supportOf(const DisplacementField &field);

private:
    glm::dvec3 inverseBox(const glm::dvec3 &yBox) const;
    bool identityAt(const glm::dvec3 &yBox) const;

    const Volume &m_volume;
    const DisplacementField *m_field = nullptr; // null when absent or zero
    int m_iterations = 3;
    glm::dmat3 m_lpsToBox { 1.0 };
    glm::dvec3 m_lpsOrigin { 0.0 };
    glm::dvec3 m_halfSpacing { 0.5 };
    // The node-unit box of cells that touch a non-zero node; outside it u is exactly zero.
    glm::dvec3 m_supportMin { 0.0 }, m_supportMax { -1.0 };
    double m_heatMax = 0.0;
};

} // namespace palpate
