// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QString>

// Internal to core (teem is a private dependency of palpate_core): include only from .cpp files.
#include <teem/nrrd.h>

namespace palpate::teemio {

// Teem's last NRRD error message (and clears it).
QString takeError();
// The bytes teem writes for `nrrd` as an attached .nrrd file (gzip or raw encoding), made in memory so that the
// caller can commit them atomically with QSaveFile.
bool writeNrrd(const Nrrd *nrrd, bool gzip, QByteArray *out, QString *error);
// Writes `bytes` to `path` through QSaveFile: the old file stays until the new one is complete.
bool saveAtomically(const QString &path, const QByteArray &bytes, QString *error);

} // namespace palpate::teemio
