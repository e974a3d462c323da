// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/dicomheader.h"
#include "core/io/loadresult.h"
#include "core/volume.h"

#include <QString>

#include <memory>
#include <vector>

class DcmFileFormat;

namespace palpate {

// Stored pixel values of every frame of one loaded file, decompressed and sign-extended from BitsStored
// by DCMTK's DicomImage, with no modality transform: slope/intercept are applied per frame by the caller.
class DicomPixels
{
public:
    ~DicomPixels();
    static std::unique_ptr<DicomPixels> decode(DcmFileFormat &file, const DicomHeader &header, QString *error);

    std::size_t count() const { return m_count; }
    // Writes values[offset .. offset+n) * slope + intercept into out (Int32 or Float32 volume memory).
    void convert(std::size_t offset, std::size_t n, double slope, double intercept, VoxelType outType, void *out) const;

private:
    DicomPixels() = default;
    struct Impl;
    std::unique_ptr<Impl> m;
    std::size_t m_count = 0;
};

// Checks that the file holds a grey-scale image Palpate can decode; an empty string when it does.
QString dicomUnsupportedReason(const DicomHeader &h);

// Integer output is exact only when every frame shares one integral slope and integral intercepts.
bool dicomNeedsFloat(const std::vector<double> &slopes, const std::vector<double> &intercepts);

// Int32 volumes whose values fit a smaller type are narrowed to it (Int16, then UInt16), UInt8 for 8-bit data.
VolumePtr narrowDicomVolume(VolumePtr v, bool eightBit, QString *error);

// Key tags of the series into Volume::metadata ("Modality", "PatientName", "WindowCenter", ...).
void fillDicomMetadata(Volume &v, const DicomHeader &first, int images);

// The per-file part of the pixel loaders: loads the whole file (pixel data included).
std::unique_ptr<DcmFileFormat> loadDicomFile(const QString &path, QString *error);

} // namespace palpate
