// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/dicomheader.h"
#include "core/io/dicomseriesinfo.h"

#include <QStringList>

#include <functional>
#include <vector>

namespace palpate {

struct DicomScanReport
{
    int filesSeen = 0;
    int filesSkipped = 0; // not DICOM, DICOMDIR, no pixel data, ...
    QStringList skipped; // "path: reason" for the first few skipped files
    bool cancelled = false;
    QString error; // set when no series was found or the path could not be read
};

// Finds the series under `path`: a folder (searched recursively), a DICOMDIR or a single file. Reads only the
// headers. progress gets 0..1 from the calling thread; returning false cancels (report->cancelled).
std::vector<DicomSeriesInfo> scanDicom(
    const QString &path, const std::function<bool(double)> &progress = {}, DicomScanReport *report = nullptr);

// The same scan, keeping each series' headers (parallel to the returned infos) for the reader.
std::vector<DicomSeriesInfo> scanDicomHeaders(const QString &path, const std::function<bool(double)> &progress,
    DicomScanReport *report, std::vector<std::vector<DicomHeader>> *headers);

} // namespace palpate
