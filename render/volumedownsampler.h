// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QString>

namespace palpate {

// A volume that does not fit the GPU (larger than GL_MAX_3D_TEXTURE_SIZE along an axis, or more bytes than the
// texture budget) is box-filtered down so it still renders, and the caller shows the returned notice. The box
// (and so every texture coordinate) stays where it was; only the spacing grows.
struct DownsampleResult
{
    ConstVolumePtr volume; // the input itself when it fits
    QString notice; // empty when nothing was done
};

DownsampleResult downsampleToFit(
    const ConstVolumePtr &volume, int maxDim, std::int64_t budgetBytes, std::size_t bytesPerTexel);

} // namespace palpate
