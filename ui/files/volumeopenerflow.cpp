// SPDX-License-Identifier: MIT
#include "ui/files/volumeopener.h"

#include "core/io/dicomscanner.h"
#include "ui/files/rawimportdialog.h"
#include "ui/files/seriesbrowserdialog.h"

#include <QApplication>
#include <QEventLoop>
#include <QFileInfo>
#include <QFutureWatcher>
#include <QProgressDialog>
#include <QTimer>
#include <QtConcurrent/QtConcurrentRun>

#include <atomic>

namespace palpate {

namespace {

// Runs work(progress) on a worker thread while a modal progress dialog keeps the GUI responsive. progress
// takes 0..1 and returns false once the user pressed Cancel.
template<typename T>
T runWithProgress(
    QWidget *parent, const QString &label, const std::function<T(const std::function<bool(double)> &)> &work)
{
    std::atomic<int> permille { 0 };
    std::atomic<bool> cancel { false };
    QProgressDialog dialog(label, QObject::tr("Cancel"), 0, 1000, parent);
    dialog.setObjectName(QStringLiteral("loadProgressDialog"));
    dialog.setWindowModality(Qt::WindowModal);
    dialog.setMinimumDuration(400); // quick loads never flash a dialog
    dialog.setAutoClose(false);
    dialog.setAutoReset(false);
    QObject::connect(&dialog, &QProgressDialog::canceled, [&] {
        cancel = true;
        dialog.setLabelText(QObject::tr("Cancelling…"));
    });
    const std::function<bool(double)> progress = [&](double p) {
        permille = std::clamp(int(p * 1000.0), 0, 999);
        return !cancel.load();
    };
    QFutureWatcher<T> watcher;
    QEventLoop loop;
    QObject::connect(&watcher, &QFutureWatcher<T>::finished, &loop, &QEventLoop::quit);
    QTimer tick;
    QObject::connect(&tick, &QTimer::timeout, [&] {
        if (dialog.wasCanceled()) // also set by QProgressDialog::cancel(), which emits no signal
            cancel = true;
        else
            dialog.setValue(permille.load());
    });
    tick.start(50);
    watcher.setFuture(QtConcurrent::run([&work, &progress] { return work(progress); }));
    if (!watcher.isFinished())
        loop.exec();
    tick.stop();
    return watcher.result();
}

bool isDicomFolderLike(const QString &path)
{
    const QFileInfo fi(path);
    return fi.isDir() || fi.fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0;
}

LoadResult cancelledResult(const QString &path)
{
    LoadResult r = LoadResult::failure(path, QObject::tr("opening cancelled"));
    r.cancelled = true;
    return r;
}

} // namespace

LoadResult VolumeOpener::open(
    QWidget *parent, const QString &path, LoadOptions options, const Loader &loader, LoadOptions *used)
{
    if (isDicomFolderLike(path) && options.seriesId.isEmpty()) {
        struct Scan
        {
            std::vector<DicomSeriesInfo> series;
            DicomScanReport report;
        };
        const Scan scan = runWithProgress<Scan>(parent,
            QObject::tr("Scanning %1 for DICOM series…").arg(QFileInfo(path).fileName()),
            [&path](const std::function<bool(double)> &progress) {
                Scan s;
                s.series = scanDicom(path, progress, &s.report);
                return s;
            });
        if (scan.report.cancelled)
            return cancelledResult(path);
        if (scan.series.empty())
            return LoadResult::failure(path, scan.report.error);
        if (scan.series.size() == 1) {
            options.seriesId = scan.series.front().id;
        } else {
            const auto chosen = SeriesBrowserDialog::choose(parent, scan.series);
            if (!chosen)
                return cancelledResult(path);
            options.seriesId = *chosen;
        }
    }
    for (;;) {
        const LoadOptions attempt = options;
        LoadResult r = runWithProgress<LoadResult>(parent, QObject::tr("Loading %1…").arg(QFileInfo(path).fileName()),
            [&](const std::function<bool(double)> &progress) {
                LoadOptions o = attempt;
                o.progress = progress;
                return loader(path, o);
            });
        if (!r.needsRawParameters || r.cancelled) {
            if (used) {
                *used = attempt;
                used->progress = nullptr;
            }
            return r;
        }
        const auto raw = RawImportDialog::ask(parent, path, options.raw);
        if (!raw)
            return cancelledResult(path);
        options.raw = *raw;
    }
}

} // namespace palpate
