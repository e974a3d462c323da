// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/volume.h"

#include <glm/glm.hpp>

#include <QLabel>

#include <optional>

namespace palpate {

// What lies under the cursor: the displayed (deformed) position and the tissue's rest position φ⁻¹(y), each
// with its LPS position, nearest voxel index and value in data units.
struct CursorSample
{
    glm::dvec3 deformedLps { 0.0 };
    glm::ivec3 deformedIndex { 0 };
    std::optional<double> deformedValue; // V'(y), interpolated as the slice draws it; none outside the box
    glm::dvec3 restLps { 0.0 };
    glm::ivec3 restIndex { 0 };
    std::optional<double> restValue; // the value of voxel restIndex; none outside the volume
};

// The status-bar read-out of the slice views' cursor.
class CursorInfo : public QLabel
{
    Q_OBJECT
public:
    explicit CursorInfo(QWidget *parent = nullptr);

    static CursorSample sample(
        const Volume &volume, const DisplacementField *field, int inverseIterations, const glm::dvec3 &deformedLps);
    static QString format(const CursorSample &s);

    void showSample(const CursorSample &s)
    {
        setText(format(s));
        m_last = s;
    }
    const std::optional<CursorSample> &last() const { return m_last; }
    void clearSample()
    {
        clear();
        m_last.reset();
    }

private:
    std::optional<CursorSample> m_last;
};

} // namespace palpate
