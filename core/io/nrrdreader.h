// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"

namespace palpate {

// A file that starts with the "NRRD000" magic (.nrrd, detached .nhdr). Reads at most 8 bytes.
bool looksLikeNrrd(const QString &path);
// The whole magic line teem understands: "NRRD0001".."NRRD0005" then a line end. Teem 1.11 leaks its line buffer
// when the version is anything else, so callers check this before handing a file to nrrdLoad.
bool hasNrrdMagicLine(const QString &path);

// NRRD through teem: raw/gzip/bzip2/ascii encodings, attached or detached data, `space directions` and
// `space origin` (any of LPS/RAS/LAS/scanner-xyz, converted to LPS) or plain `spacings`; key:=value pairs
// go into Volume::metadata. 2D images load as one slice; 64-bit and double voxels become float32 (warned).
LoadResult readNrrd(const QString &path, const LoadOptions &options = {});

} // namespace palpate
