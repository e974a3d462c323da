// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/raycast/camera.h"
#include "core/raycast/rendersettings.h"
#include "core/tf/transferfunction.h"

#include <glm/glm.hpp>

#include <QByteArray>
#include <QString>

#include <optional>

namespace palpate {

// A `.palpate` session (DESIGN.md, "Files written by Palpate"): what to load and how, and the state to put
// back on top of it. Paths are stored relative to the session file by SessionFile; here they are as given.
//
// JSON: {"format": "palpate-session", "version": 1,
//        "volume": {"source", "seriesId", "raw": {"dims", "type", "bigEndian", "headerSkip", "spacing"}},
//        "transferFunction": <TransferFunction::toJson object>, "camera": {...}, "renderSettings": {...},
//        "deformation": "<state file>" (absent: none), "crosshair": [x, y, z] (LPS mm),
//        "window": {"geometry": base64, "state": base64, "maximisedView": -1..3, "layout": name}}
// "layout" came later than version 1's first files: a session without it opens in the 2×2 layout.
struct Session
{
    static constexpr int kVersion = 1;

    QString volumeSource; // a path or "phantom:..."
    LoadOptions loadOptions; // raw parameters and DICOM series id; the progress callback is not stored
    TransferFunction transferFunction;
    Camera camera;
    RenderSettings renderSettings;
    QString deformationFile; // empty: the session has no deformation
    std::optional<glm::dvec3> crosshair;
    QByteArray windowGeometry; // QMainWindow::saveGeometry(), opaque here
    QByteArray windowState; // QMainWindow::saveState()
    int maximisedView = -1; // ViewLayout index, -1: all views shown
    // The arrangement of the views, by the name ViewLayout gives it ("2x2", "3d", "3d-column", "slices"); empty:
    // not recorded (an older session), which opens as 2×2. Kept as a string here: core knows no widgets, and a name
    // this build does not know (a newer Palpate's) opens as 2×2 rather than refusing the whole session.
    QString layout;

    QByteArray toJson() const;
    // nullopt with the reason in *error when the text is not a session or a field has the wrong shape.
    static std::optional<Session> fromJson(const QByteArray &json, QString *error);

    bool operator==(const Session &o) const;
};

} // namespace palpate
