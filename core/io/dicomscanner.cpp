// SPDX-License-Identifier: MIT
#include "core/io/dicomscanner.h"

#include <QDirIterator>
#include <QFileInfo>
#include <QLoggingCategory>

#include <map>

namespace palpate {

Q_LOGGING_CATEGORY(lcDicomScan, "palpate.io.dicom.scan", QtInfoMsg)

namespace {

constexpr int kMaxSkippedListed = 20;

void skip(DicomScanReport &r, const QString &path, const QString &why)
{
    ++r.filesSkipped;
    if (r.skipped.size() < kMaxSkippedListed)
        r.skipped << QStringLiteral("%1: %2").arg(path, why);
    qCDebug(lcDicomScan) << "skipped" << path << why;
}

std::vector<QString> collectFiles(const QString &path, DicomScanReport &r)
{
    const QFileInfo fi(path);
    std::vector<QString> files;
    if (fi.isDir()) {
        QDirIterator it(path, QDir::Files | QDir::Readable | QDir::NoDotAndDotDot, QDirIterator::Subdirectories);
        while (it.hasNext())
            files.push_back(it.next());
        std::sort(files.begin(), files.end());
        return files;
    }
    if (!fi.isFile()) {
        r.error = QStringLiteral("no such file or folder");
        return files;
    }
    if (fi.fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0) {
        QString why;
        if (auto listed = readDicomDirectory(path, &why))
            return *listed;
        r.error = why;
        return files;
    }
    files.push_back(path);
    return files;
}

} // namespace

std::vector<DicomSeriesInfo> scanDicomHeaders(const QString &path, const std::function<bool(double)> &progress,
    DicomScanReport *reportOut, std::vector<std::vector<DicomHeader>> *headersOut)
{
    DicomScanReport local;
    DicomScanReport &r = reportOut ? *reportOut : local;
    r = DicomScanReport {};
    std::vector<QString> files = collectFiles(path, r);
    if (!r.error.isEmpty())
        return {};

    // A single DICOMDIR among the files (opened as a file above, or found in the folder) lists the same
    // images the folder walk finds, so it is simply skipped as "not an image".
    std::map<QString, std::vector<DicomHeader>> groups;
    for (std::size_t i = 0; i < files.size(); ++i) {
        if (progress && !progress(double(i) / double(files.size()))) {
            r.cancelled = true;
            r.error = QStringLiteral("scan cancelled");
            return {};
        }
        ++r.filesSeen;
        QString why;
        auto h = readDicomHeader(files[i], &why);
        if (!h) {
            skip(r, files[i], why);
            continue;
        }
        if (h->isDirectory) {
            skip(r, files[i], QStringLiteral("a DICOMDIR index"));
            continue;
        }
        if (!h->hasPixelData || h->rows <= 0 || h->columns <= 0) {
            skip(r, files[i],
                QStringLiteral("no image pixel data (%1)").arg(h->modality.isEmpty() ? h->sopClassUid : h->modality));
            continue;
        }
        if (h->seriesInstanceUid.isEmpty())
            h->seriesInstanceUid = QStringLiteral("(no SeriesInstanceUID) %1").arg(QFileInfo(files[i]).absolutePath());
        groups[h->splitKey()].push_back(std::move(*h));
    }
    if (progress)
        progress(1.0);

    std::map<QString, int> perUid;
    for (const auto &[key, hs] : groups)
        ++perUid[hs.front().seriesInstanceUid];
    std::map<QString, int> seen;
    std::vector<DicomSeriesInfo> out;
    for (auto &[key, hs] : groups) {
        const DicomHeader &h = hs.front();
        DicomSeriesInfo s;
        const int part = ++seen[h.seriesInstanceUid];
        s.id = perUid[h.seriesInstanceUid] > 1 ? QStringLiteral("%1#%2").arg(h.seriesInstanceUid).arg(part)
                                               : h.seriesInstanceUid;
        s.seriesInstanceUid = h.seriesInstanceUid;
        s.patientName = h.patientName;
        s.patientId = h.patientId;
        s.studyDate = h.studyDate;
        s.studyDescription = h.studyDescription;
        s.seriesDescription = h.seriesDescription;
        s.modality = h.modality;
        s.seriesNumber = h.seriesNumber;
        s.rows = h.rows;
        s.columns = h.columns;
        for (const DicomHeader &x : hs) {
            s.sliceCount += x.frames;
            s.files << x.path;
        }
        out.push_back(s);
        if (headersOut)
            headersOut->push_back(std::move(hs));
    }
    if (out.empty())
        r.error = QStringLiteral("no DICOM images found (%1 file(s) looked at%2)")
                      .arg(r.filesSeen)
                      .arg(r.skipped.isEmpty() ? QString() : QStringLiteral("; ") + r.skipped.first());
    return out;
}

std::vector<DicomSeriesInfo> scanDicom(
    const QString &path, const std::function<bool(double)> &progress, DicomScanReport *report)
{
    return scanDicomHeaders(path, progress, report, nullptr);
}

} // namespace palpate
