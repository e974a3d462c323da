// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"
#include "core/io/rawlayout.h"

#include <QMap>

#include <optional>

namespace palpate {

// A detached NRRD header (.nhdr) whose data is one uncompressed raw file: the sidecar RawWriter writes and the
// simplest headers tools put beside RAW files. Anything else (attached data, gzip, text, LIST, 4-D) is refused
// with a clear reason; the full NRRD reader (issue 7) handles those and is tried before this one.
struct RawNhdrHeader
{
    QString dataPath; // resolved against the header's folder
    RawLayout layout;
    QMap<QString, QString> keyValues; // key:=value pairs
    QStringList warnings;
};

std::optional<RawNhdrHeader> parseRawNhdr(const QString &nhdrPath, QString *error);
LoadResult readRawNhdr(const QString &nhdrPath, const LoadOptions &options = {});

} // namespace palpate
