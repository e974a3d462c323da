// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QString>

// Internal to core (teem is a private dependency of palpate_core): include only from .cpp files.
#include <teem/nrrd.h>

namespace palpate::teemio {

// Teem's last NRRD error message (and clears it).
QString takeError();
// The bytes teem writes for `nrrd` as a gzip-compressed attached .nrrd file, made in memory so that the caller
// can commit them atomically with QSaveFile.
bool writeGzipNrrd(const Nrrd *nrrd, QByteArray *out, QString *error);
// Writes `bytes` to `path` through QSaveFile: the old file stays until the new one is complete.
bool saveAtomically(const QString &path, const QByteArray &bytes, QString *error);

} // namespace palpate::teemio
