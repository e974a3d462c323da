// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"
#include "core/io/rawlayout.h"

namespace palpate {

// Reads the voxels `layout` describes from `dataPath`. The file size must be exactly headerSkip + the voxel
// bytes (otherwise the error names both sizes). Voxels are read straight into the Volume's buffer in chunks
// (progress and cancel between chunks) and byte-swapped in place, so loading needs one copy of the voxels.
// `reportPath` is the path errors name (the header a user opened, which may differ from the data file).
LoadResult readRawVolume(
    const QString &dataPath, const RawLayout &layout, const LoadOptions &options = {}, const QString &reportPath = {});

// RawParameters (command line, import dialog) with their defaults applied; nullopt when dims or type is missing.
std::optional<RawLayout> rawLayoutFromParameters(const RawParameters &parameters);

} // namespace palpate
