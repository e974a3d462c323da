// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"

namespace palpate {

// .nii, .nii.gz, .hdr (with its .img), or any file starting with a NIfTI-1/2 header (sizeof_hdr 348 or 540,
// either byte order). Reads at most 4 bytes.
bool looksLikeNifti(const QString &path);

// NIfTI-1 and NIfTI-2 through nifticlib: voxel types, scl_slope/scl_inter (float output when they scale),
// pixdim, sform (preferred) or qform converted from RAS to LPS. 4D files load their first volume, with a warning.
LoadResult readNifti(const QString &path, const LoadOptions &options = {});

} // namespace palpate
