// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationgrid.h"
#include "core/pacs/pacsserver.h"

#include <QColor>
#include <QList>

class QSettings;

namespace palpate {

// The user's defaults, kept in QSettings ("preferences/..."): the deformation grid a new volume gets, the
// interactive frame-time target, the inverse iterations of the deformed sampling, the 3D background and the DICOM
// servers (kept apart, as "pacs/servers", by PacsServerSettings).
struct Preferences
{
    int gridNodes = DeformationGrid::defaultNodes;
    double targetFrameMs = 50.0;
    int inverseIterations = 6; // the refined frame's (RenderSettings::inverseIterations)
    QColor background = Qt::black;
    QList<PacsServer> pacsServers;

    static Preferences load(); // from the default QSettings; out-of-range values fall back to the defaults
    void save() const;
    static Preferences load(QSettings &settings);
    void save(QSettings &settings) const;

    bool operator==(const Preferences &) const = default;
};

} // namespace palpate
