// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"
#include "core/io/rawlayout.h"

#include <optional>

namespace palpate {

// The three DEN-like layouts of formats.md §1: the 62-byte Levoy/VolPack header (bighead.den), the 6-byte KCT
// "Dennerlein" header (u16 dimy, dimx, dimz; type from the file size) and Voreen's 6-byte binary .dat
// (u16 x, y, z; uint16 voxels).
enum class DenVariant { Levoy, Kct6, Voreen6 };

struct DenHeader
{
    DenVariant variant = DenVariant::Levoy;
    RawLayout layout;
    QString formatName; // for metadata and messages
    QStringList warnings;
};

// Applies the detection rules of formats.md §1d, steps 1–2, to the file's first bytes and its size. A Levoy
// header counts only when map_length equals nx·ny·nz and the size is 62 + map_length; otherwise the 6-byte
// variants are tried (a KCT file 256 voxels wide starts with the bytes of a byte-swapped Levoy magic).
// Returns nullopt with *whyNot saying what did not fit.
std::optional<DenHeader> probeDenHeader(const QString &path, QString *whyNot = nullptr);

// Reads a DEN file (any of the variants); the error names the file and what did not fit.
LoadResult readDen(const QString &path, const LoadOptions &options = {});

} // namespace palpate
