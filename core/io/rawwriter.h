// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QString>

namespace palpate {

enum class RawHeaderKind {
    Nhdr, // NRRD0004 detached header: keeps spacing, origin and direction (LPS)
    VoreenDat, // Voreen .dat text header: keeps spacing only
};

struct WriteResult
{
    QString path; // the file that failed, or the header written
    QString error; // empty on success
    QString dataPath; // the RAW file written
    QString headerPath; // the header written beside it
    bool ok() const { return error.isEmpty(); }
    QString message() const { return QStringLiteral("%1: %2").arg(path, error); }
};

// Writes the voxels little-endian, x fastest, to `rawPath` and a header named after it (`.raw` → `.nhdr` /
// `.dat`) in the same folder. Both go through QSaveFile, so a failure never leaves a half-written file behind.
WriteResult writeRawVolume(const Volume &volume, const QString &rawPath, RawHeaderKind header);

} // namespace palpate
