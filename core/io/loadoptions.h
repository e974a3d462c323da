// SPDX-License-Identifier: MIT
#pragma once

#include "core/voxeltype.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <functional>
#include <optional>

namespace palpate {

// What a headerless RAW file cannot say about itself. Anything left unset is taken from the file name
// (Open SciVis `name_WxHxD_type.raw`) or a Voreen `.dat` / NRRD `.nhdr` header beside it.
struct RawParameters
{
    std::optional<glm::ivec3> dims;
    std::optional<VoxelType> type;
    std::optional<bool> bigEndian; // default little-endian
    std::optional<std::int64_t> headerSkip; // bytes; default 0
    std::optional<glm::dvec3> spacing; // mm; default 1 1 1

    bool complete() const { return dims.has_value() && type.has_value(); }
};

struct LoadOptions
{
    RawParameters raw;
    // Called from the loading thread with progress 0..1; return false to cancel.
    std::function<bool(double)> progress;
    // DICOM: which series of a folder to load (SeriesInstanceUID plus split key); empty picks the only one.
    QString seriesId;
};

} // namespace palpate
