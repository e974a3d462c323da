// SPDX-License-Identifier: MIT
// palpate-bench dicom-scan [DIR] [--count N] [--source FILE]
// Times scanDicom() (headers only) and readDicom() (the whole series) on a folder. Without an existing
// DIR of files, it first writes N (default 1000) copies of pydicom's MR_small.dcm into DIR, each with its
// own SOPInstanceUID, InstanceNumber and slice position, so they form one 64×64×N series.
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "benchregistry.h"

#include "core/io/dicomreader.h"
#include "core/io/dicomscanner.h"

#include "dcmtk/dcmdata/dctk.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QTemporaryDir>

#include <cstdio>

namespace {

using namespace palpate;

bool makeSeries(const QString &source, const QString &dir, int count)
{
    DcmFileFormat ff;
    if (ff.loadFile(QFile::encodeName(source).constData()).bad()) {
        std::fprintf(stderr, "cannot read %s\n", qPrintable(source));
        return false;
    }
    DcmDataset *ds = ff.getDataset();
    char uid[100];
    const OFString series = dcmGenerateUniqueIdentifier(uid, SITE_SERIES_UID_ROOT);
    ds->putAndInsertString(DCM_SeriesInstanceUID, series.c_str());
    for (int i = 0; i < count; ++i) {
        ds->putAndInsertString(DCM_SOPInstanceUID, dcmGenerateUniqueIdentifier(uid, SITE_INSTANCE_UID_ROOT));
        ds->putAndInsertString(DCM_InstanceNumber, QByteArray::number(i + 1).constData());
        ds->putAndInsertString(DCM_ImagePositionPatient,
            QStringLiteral("-83.9063\\-91.2\\%1").arg(6.6406 + 1.5 * i).toLatin1().constData());
        const QString path = QDir(dir).filePath(QStringLiteral("IM%1").arg(i, 5, 10, QLatin1Char('0')));
        if (ff.saveFile(QFile::encodeName(path).constData(), EXS_LittleEndianExplicit).bad()) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(path));
            return false;
        }
    }
    return true;
}

int runDicomScan(const QStringList &argsIn)
{
    QStringList args = argsIn;
    int count = 1000;
    QString source = QStringLiteral("/usr/lib/python3/dist-packages/pydicom/data/test_files/MR_small.dcm");
    QString dir;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == u"--count" && i + 1 < args.size())
            count = args[++i].toInt();
        else if (args[i] == u"--source" && i + 1 < args.size())
            source = args[++i];
        else
            dir = args[i];
    }
    QTemporaryDir tmp;
    if (dir.isEmpty())
        dir = tmp.path();
    QDir().mkpath(dir);
    if (QDir(dir).entryList(QDir::Files).isEmpty()) {
        QElapsedTimer w;
        w.start();
        if (!makeSeries(source, dir, count))
            return 1;
        std::printf("wrote %d files from %s into %s in %.2f s\n", count, qPrintable(source), qPrintable(dir),
            w.elapsed() / 1000.0);
    }
    QElapsedTimer t;
    t.start();
    DicomScanReport report;
    const auto series = scanDicom(dir, {}, &report);
    const double scanS = t.nsecsElapsed() / 1e9;
    std::printf("dicom-scan: %d files, %zu series, %d skipped: %.3f s (%.0f files/s)\n", report.filesSeen,
        series.size(), report.filesSkipped, scanS, report.filesSeen / scanS);
    if (series.size() != 1)
        return series.empty() ? 1 : 0;
    t.restart();
    const LoadResult r = readDicom(dir);
    const double loadS = t.nsecsElapsed() / 1e9;
    if (!r.ok()) {
        std::fprintf(stderr, "load failed: %s\n", qPrintable(r.message()));
        return 1;
    }
    std::printf("dicom-load (scan + decode + sort): %d×%d×%d %s in %.3f s%s\n", r.volume->dims().x, r.volume->dims().y,
        r.volume->dims().z, qPrintable(voxelTypeName(r.volume->voxelType())), loadS,
        r.warnings.isEmpty()
            ? ""
            : qPrintable(QStringLiteral(" (warnings: ") + r.warnings.join(QStringLiteral("; ")) + QLatin1Char(')')));
    return 0;
}

const bool registered = palpate::bench::registerCommand(QStringLiteral("dicom-scan"),
    QStringLiteral("scan and load a DICOM folder (makes 1000 files if DIR is empty)"), runDicomScan);

} // namespace
