// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QString>

namespace palpate {

// Writes a volume with its geometry (LPS spacing, origin, direction) and data units, chosen by extension:
// .nrrd (teem, gzip, `space: left-posterior-superior`, metadata as key:=value) or .nii / .nii.gz (nifticlib,
// NIfTI-1, sform and qform in RAS). The file is written to a temporary folder first and then goes through
// QSaveFile, so a failed or interrupted save leaves any existing file untouched and no partial file behind.
bool saveVolume(const Volume &volume, const QString &path, QString *error = nullptr);

// The extensions saveVolume understands (for file dialogs): "nrrd", "nii", "nii.gz".
bool isWritableVolumePath(const QString &path);

// The format writers; they write straight to `path` (saveVolume calls them on a temporary path).
bool writeNrrdFile(const Volume &volume, const QString &path, QString *error);
bool writeNiftiFile(const Volume &volume, const QString &path, QString *error);

} // namespace palpate
