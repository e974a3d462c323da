// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/inversedisplacement.h"

#include <QString>

#include <optional>

namespace palpate {

// Writes an InverseDisplacement for ITK / 3D Slicer, every file through QSaveFile:
//  - .nrrd: teem, float, sizes 3 nx ny nz, kinds vector domain domain domain, space left-posterior-superior,
//    space directions none + the grid axes, space origin, gzip (the form ITK's NrrdImageIO writes).
//  - .mha: MetaImage, written here (no library on Debian writes it): ElementNumberOfChannels 3, MET_FLOAT,
//    TransformMatrix column by column, Offset, ElementSpacing, zlib-compressed LOCAL data.
//  - .nii.gz: nifticlib, dim = [5, nx, ny, nz, 1, 3, 1, 1], intent 1007 (NIFTI_INTENT_VECTOR), float32.
//    The sform/qform are the grid in RAS as NIfTI requires, but the vectors stay in LPS, as ANTs writes its
//    warps and ITK reads intent 1007 (it converts only intent 1006, and only since ITK 5.3's fix).
class DeformationExport
{
public:
    enum class Format { Nrrd, MetaImage, Nifti };

    static std::optional<Format> formatForPath(const QString &path); // by extension
    // compress = false writes raw NRRD / uncompressed MHA data (.nii.gz is gzip by its name).
    static bool write(
        const QString &path, const InverseDisplacement &field, Format format, QString *error, bool compress = true);
    static bool write(
        const QString &path, const InverseDisplacement &field, QString *error, bool compress = true); // by extension

private:
    static bool writeNrrd(const QString &path, const InverseDisplacement &field, bool compress, QString *error);
    static bool writeMetaImage(const QString &path, const InverseDisplacement &field, bool compress, QString *error);
    static bool writeNifti(const QString &path, const InverseDisplacement &field, QString *error);
};

} // namespace palpate
