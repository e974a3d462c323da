// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/dicomheader.h"
#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"

#include <vector>

namespace palpate {

// True for a folder, a DICOMDIR, a file with the "DICM" preamble, or a preamble-less file whose first
// element is a DICOM group 0002/0008 tag. Cheap: reads at most 132 bytes.
bool looksLikeDicom(const QString &path);

// path: a folder (recursive), a DICOMDIR or one file (a single slice or a multi-frame object). With several
// series, options.seriesId (a DicomSeriesInfo::id from scanDicom) picks one; without it the result is an
// error that lists them. Values come out in data units (HU for CT, Gy for RT dose).
LoadResult readDicom(const QString &path, const LoadOptions &options = {});

// The parts readDicom is made of, for callers that already scanned.
LoadResult readDicomSlices(const QString &path, const std::vector<DicomHeader> &headers, const LoadOptions &options);
LoadResult readDicomMultiFrame(const QString &path, const DicomHeader &header, const LoadOptions &options);

} // namespace palpate
