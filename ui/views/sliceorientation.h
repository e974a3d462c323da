// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <QString>

namespace palpate {

enum class SliceOrientation { Axial, Coronal, Sagittal };

// Screen axes of each slice view in LPS patient space (L = +x, P = +y, S = +z), in the radiological convention:
// axial and coronal show the patient's right on the screen's left, anterior (axial) or superior (coronal,
// sagittal) at the top, and the sagittal view has anterior on the left.
struct SliceAxes
{
    glm::dvec3 right; // LPS direction of screen +x
    glm::dvec3 down; // LPS direction of screen +y
    glm::dvec3 normal;
    QString leftLabel, rightLabel, topLabel, bottomLabel;

    static SliceAxes of(SliceOrientation o)
    {
        switch (o) {
        case SliceOrientation::Axial:
            return { { 1, 0, 0 }, { 0, 1, 0 }, { 0, 0, 1 }, QStringLiteral("R"), QStringLiteral("L"),
                QStringLiteral("A"), QStringLiteral("P") };
        case SliceOrientation::Coronal:
            return { { 1, 0, 0 }, { 0, 0, -1 }, { 0, 1, 0 }, QStringLiteral("R"), QStringLiteral("L"),
                QStringLiteral("S"), QStringLiteral("I") };
        case SliceOrientation::Sagittal:
            break;
        }
        return { { 0, 1, 0 }, { 0, 0, -1 }, { 1, 0, 0 }, QStringLiteral("A"), QStringLiteral("P"), QStringLiteral("S"),
            QStringLiteral("I") };
    }
    static QString name(SliceOrientation o)
    {
        switch (o) {
        case SliceOrientation::Axial:
            return QStringLiteral("axial");
        case SliceOrientation::Coronal:
            return QStringLiteral("coronal");
        case SliceOrientation::Sagittal:
            break;
        }
        return QStringLiteral("sagittal");
    }
};

} // namespace palpate
