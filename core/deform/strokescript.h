// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/strokelog.h"
#include "core/volumegeometry.h"

#include <QByteArray>
#include <QString>

#include <glm/glm.hpp>

#include <optional>
#include <vector>

namespace palpate {

// A stroke as a user scripts it (palpate --strokes, Deformation ▸ Export/Replay Strokes), in LPS patient mm:
//   { "strokes": [ { "tool": "grab", "at": [x, y, z], "drag": [dx, dy, dz], "radius": 20 },
//                  { "tool": "push", "from": [x, y, z], "to": [x, y, z], "radius": 15, "influence": 60 },
//                  { "tool": "reset" } ] }
// `at` is the material point grabbed (its rest position); a push sweeps its sphere (deformed space) from `from`
// to `to`. `influence` (mm) is optional: DeformationEngine::defaultInfluenceMm(radius) when absent.
struct ScriptedStroke
{
    enum class Tool { Grab, Push, Reset };
    Tool tool = Tool::Grab;
    glm::dvec3 a { 0.0 }; // grab: at; push: from
    glm::dvec3 b { 0.0 }; // grab: drag; push: to
    double radius = 0.0;
    double influence = 0.0;

    bool operator==(const ScriptedStroke &) const = default;
};

class StrokeScript
{
public:
    // Parses and checks against the volume (every point inside its box, radius and influence positive); on any
    // error returns nullopt with a message naming the stroke ("stroke 3 (push): ...") in *error.
    static std::optional<std::vector<ScriptedStroke>> parse(
        const QByteArray &json, const VolumeGeometry &volume, QString *error);
    static QByteArray write(const std::vector<ScriptedStroke> &strokes);

    // The strokes of an engine's log, in the script's terms: each grab as itself, each run of pushes up to the
    // Settle that ends it as one sweep from its first to its last centre, resets as resets.
    static std::vector<ScriptedStroke> fromLog(const StrokeLog &log, const VolumeGeometry &volume);
};

} // namespace palpate
