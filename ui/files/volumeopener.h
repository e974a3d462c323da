// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"

#include <functional>

class QWidget;

namespace palpate {

// The interactive File ▸ Open flow. Scanning and loading run on a worker thread (QtConcurrent) behind a
// progress dialog with Cancel; a DICOM folder or DICOMDIR with several series shows the series browser;
// a headerless RAW file (needsRawParameters) shows the RAW import dialog and is retried with its answers.
// A cancelled flow returns a result with cancelled = true. The caller shows errors and warnings.
class VolumeOpener
{
public:
    using Loader = std::function<LoadResult(const QString &path, const LoadOptions &options)>;

    // Loads through loadVolume() (core/io/volumeloader.h). *used (when given) receives the options the load
    // ran with, including the series the browser chose and the RAW import dialog's answers (sessions keep them).
    static LoadResult open(QWidget *parent, const QString &path, LoadOptions options, LoadOptions *used = nullptr);
    // The same flow with another loader (tests, or a caller with its own dispatcher).
    static LoadResult open(
        QWidget *parent, const QString &path, LoadOptions options, const Loader &loader, LoadOptions *used = nullptr);
};

} // namespace palpate
