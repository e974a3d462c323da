// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace palpate {

// One user operation on the deformation, in box mm (see DisplacementField): a grab at a material point with
// a radius and a drag vector, a push by a sphere (centre in deformed space, radius), or a reset.
struct Stroke
{
    enum class Kind { Grab, Push, Reset, Settle }; // Settle: the relaxation after release that ends a stroke
    Kind kind = Kind::Grab;
    glm::dvec3 point { 0.0 };
    glm::dvec3 vector { 0.0 }; // grab: the drag in mm; push: the unit direction it was driven in (0: none)
    double radius = 0.0;
    double influence = 0.0; // mm from the stroke's point beyond which nothing moves; 0: not anchored

    bool operator==(const Stroke &) const = default;

    // "grab px py pz vx vy vz r [influence]": doubles printed with 17 significant digits, so parsing gives them back
    // exactly.
    QString toText() const;
    static std::optional<Stroke> fromText(const QString &text);
};

// The ordered list of strokes that built a deformation; saved with the state (DeformationStateFile).
class StrokeLog
{
public:
    const std::vector<Stroke> &strokes() const { return m_strokes; }
    int size() const { return int(m_strokes.size()); } // log entries: every grab, push step, reset and settle
    // What a user calls strokes: each press-to-release (ended by a Settle) and each reset; a log from before
    // settling existed counts its entries.
    int userStrokeCount() const;
    bool isEmpty() const { return m_strokes.empty(); }
    void append(const Stroke &s) { m_strokes.push_back(s); }
    bool removeLast(const Stroke &s); // undo: drops the last stroke if it is s
    void clear() { m_strokes.clear(); }

    // Strokes joined by ';'. fromText() fails (nullopt) on any malformed stroke.
    QString toText() const;
    static std::optional<StrokeLog> fromText(const QString &text);

    bool operator==(const StrokeLog &) const = default;

private:
    std::vector<Stroke> m_strokes;
};

} // namespace palpate
