// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace palpate {

// The attributes of one DICOM file that grouping, sorting and the series browser need. Reading it skips
// large elements (pixel data stays on disk), so a folder of thousands of files scans quickly.
struct DicomHeader
{
    QString path;
    QString sopClassUid;
    QString transferSyntaxUid;
    QString seriesInstanceUid;
    QString modality;
    QString patientName;
    QString patientId;
    QString studyDate;
    QString studyDescription;
    QString seriesDescription;
    QString manufacturer;
    QString photometric;
    QString windowCenter; // first value of (0028,1050), as written
    QString windowWidth;
    QString doseUnits;
    int seriesNumber = 0;
    int instanceNumber = 0;
    int rows = 0;
    int columns = 0;
    int frames = 1;
    int samplesPerPixel = 1;
    int bitsAllocated = 0;
    int bitsStored = 0;
    int pixelRepresentation = 0;
    bool hasPixelData = false;
    bool isDirectory = false; // a DICOMDIR (media storage directory)
    bool hasModalityLut = false; // (0028,3000): a table instead of slope/intercept
    bool hasPerFrameGroups = false; // enhanced multi-frame
    std::optional<glm::dvec3> position; // ImagePositionPatient, LPS mm
    std::optional<std::array<double, 6>> orientation; // ImageOrientationPatient: row cosines, column cosines
    std::optional<glm::dvec2> pixelSpacing; // as stored: (row spacing, column spacing)
    double slope = 1.0;
    double intercept = 0.0;
    double sliceThickness = 0.0;
    double spacingBetweenSlices = 0.0;
    double doseGridScaling = 0.0;
    std::vector<double> gridFrameOffsets;

    // Transfer syntaxes DCMTK on Debian cannot decode (JPEG 2000, HTJ2K, MPEG, ...): a sentence, else empty.
    QString unsupportedSyntaxReason() const;
    // Grouping key: series UID, image size, orientation rounded to 1e-3.
    QString splitKey() const;
};

// Reads the attributes of one file (pixel data skipped). nullopt with *error when it is not readable DICOM.
std::optional<DicomHeader> readDicomHeader(const QString &path, QString *error);

// Image-file paths a DICOMDIR references, resolved against its folder (case-insensitively when needed).
std::optional<std::vector<QString>> readDicomDirectory(const QString &path, QString *error);

// Registers DCMTK's RLE, JPEG and JPEG-LS decoders once per process (thread-safe) and quiets its logger.
void ensureDicomCodecs();

} // namespace palpate
