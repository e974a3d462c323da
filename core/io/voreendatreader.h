// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"
#include "core/io/rawlayout.h"

#include <QMap>

#include <optional>

namespace palpate {

// A Voreen / TU Wien `.dat` text header (formats.md §2c): `Key: values` lines naming a raw file beside it.
struct VoreenDatHeader
{
    QString dataPath; // ObjectFileName, resolved against the header's folder
    RawLayout layout;
    QMap<QString, QString> metadata; // Modality, Unit, ... as given
    QStringList warnings;
};

// True when the bytes look like a Voreen text header (printable text with an ObjectFileName or Resolution key).
bool looksLikeVoreenDatText(const QByteArray &head);

// Parses the header; nullopt with *error (no path prefix) when a required key is missing or malformed.
std::optional<VoreenDatHeader> parseVoreenDat(const QString &datPath, QString *error);

// Parses the header and reads the raw file it names.
LoadResult readVoreenDat(const QString &datPath, const LoadOptions &options = {});

} // namespace palpate
