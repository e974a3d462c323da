// SPDX-License-Identifier: MIT
#include "core/io/dicomreader.h"

#include "core/io/dicompixels.h"
#include "core/io/dicomscanner.h"
#include "core/io/dicomstack.h"

#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>

#include <cctype>
#include <cmath>

// DcmFileFormat is only forward-declared in dicompixels.h; the unique_ptr needs the full type.
#include "dcmtk/config/osconfig.h"
#include "dcmtk/dcmdata/dcfilefo.h"

namespace palpate {

Q_LOGGING_CATEGORY(lcDicom, "palpate.io.dicom")

bool looksLikeDicom(const QString &path)
{
    const QFileInfo fi(path);
    if (fi.isDir() || fi.fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0)
        return true;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray head = f.read(132);
    if (head.size() == 132 && head.mid(128, 4) == "DICM")
        return true;
    if (head.size() < 8)
        return false;
    // No preamble (old ACR-NEMA style, e.g. pydicom's no_meta.dcm): the first tag is (0008,xxxx) or
    // (0002,xxxx), little or big endian, followed by an explicit VR or a plausible implicit length.
    const auto b = reinterpret_cast<const unsigned char *>(head.constData());
    const bool groupLe = (b[0] == 0x08 || b[0] == 0x02) && b[1] == 0x00;
    const bool groupBe = b[0] == 0x00 && (b[1] == 0x08 || b[1] == 0x02);
    if (!groupLe && !groupBe)
        return false;
    const bool vr = std::isupper(b[4]) && std::isupper(b[5]);
    const quint32 len
        = groupLe ? quint32(b[4]) | quint32(b[5]) << 8 | quint32(b[6]) << 16 | quint32(b[7]) << 24 : 0xffffffffu;
    return vr || len < 1024;
}

namespace {

LoadResult fail(const QString &path, const QString &why)
{
    qCInfo(lcDicom).noquote() << path << why;
    return LoadResult::failure(path, why);
}

bool reportProgress(const LoadOptions &o, double p)
{
    return !o.progress || o.progress(p);
}

LoadResult cancelled(const QString &path)
{
    LoadResult r = LoadResult::failure(path, QStringLiteral("loading cancelled"));
    r.cancelled = true;
    return r;
}

} // namespace

LoadResult readDicomSlices(const QString &path, const std::vector<DicomHeader> &headers, const LoadOptions &options)
{
    if (headers.empty())
        return fail(path, QStringLiteral("no DICOM images to load"));
    const DicomHeader &first = headers.front();
    for (const DicomHeader &h : headers) {
        const QString why = dicomUnsupportedReason(h);
        if (!why.isEmpty())
            return fail(h.path, why);
        if (h.rows != first.rows || h.columns != first.columns)
            return fail(path,
                QStringLiteral("images differ in size (%1×%2 and %3×%4)")
                    .arg(first.columns)
                    .arg(first.rows)
                    .arg(h.columns)
                    .arg(h.rows));
    }
    if (headers.size() == 1 && first.frames > 1)
        return readDicomMultiFrame(path, first, options);
    if (std::any_of(headers.begin(), headers.end(), [](const DicomHeader &h) { return h.frames > 1; }))
        return fail(path,
            QStringLiteral("the series mixes %1 files with multi-frame objects; open one multi-frame file on its own")
                .arg(headers.size()));

    QStringList warnings;
    std::array<double, 6> iop { 1, 0, 0, 0, 1, 0 };
    if (first.orientation)
        iop = *first.orientation;
    else
        warnings << QStringLiteral("no ImageOrientationPatient: assuming axial slices");
    const bool havePositions
        = std::all_of(headers.begin(), headers.end(), [](const DicomHeader &h) { return h.position.has_value(); });
    const double fallback = first.spacingBetweenSlices > 0 ? first.spacingBetweenSlices
                                                           : (first.sliceThickness > 0 ? first.sliceThickness : 1.0);
    std::vector<glm::dvec3> positions;
    std::vector<int> instances;
    for (const DicomHeader &h : headers) {
        instances.push_back(h.instanceNumber);
        positions.push_back(havePositions ? *h.position : glm::dvec3(0.0, 0.0, fallback * h.instanceNumber));
    }
    if (!havePositions && headers.size() > 1)
        warnings << QStringLiteral(
            "no ImagePositionPatient: slices ordered by InstanceNumber, %1 mm apart (from SliceThickness)")
                        .arg(fallback);
    DicomStack stack = sortDicomStack(positions, iop, instances, fallback);
    warnings += stack.warnings;

    VolumeGeometry g;
    g.dims = glm::ivec3(first.columns, first.rows, int(stack.order.size()));
    if (first.pixelSpacing)
        g.spacing
            = glm::dvec3(first.pixelSpacing->y, first.pixelSpacing->x, stack.sliceSpacing); // PixelSpacing = row\column
    else {
        g.spacing = glm::dvec3(1.0, 1.0, stack.sliceSpacing);
        warnings << QStringLiteral("no PixelSpacing: assuming 1 mm pixels");
    }
    g.spacing.z = std::abs(g.spacing.z) > 0 ? std::abs(g.spacing.z) : 1.0;
    g.origin = stack.origin;
    g.direction = stack.direction;

    std::vector<double> slopes, intercepts;
    for (int i : stack.order) {
        slopes.push_back(headers[std::size_t(i)].slope);
        intercepts.push_back(headers[std::size_t(i)].intercept);
    }
    const bool useFloat = dicomNeedsFloat(slopes, intercepts);
    QString error;
    VolumePtr vol = Volume::create(g, useFloat ? VoxelType::Float32 : VoxelType::Int32, &error);
    if (!vol)
        return fail(path, error);
    const std::size_t sliceVoxels = std::size_t(g.dims.x) * std::size_t(g.dims.y);
    const std::size_t outSize = voxelTypeSize(vol->voxelType());
    bool eightBit = true;
    for (std::size_t k = 0; k < stack.order.size(); ++k) {
        if (!reportProgress(options, double(k) / double(stack.order.size())))
            return cancelled(path);
        const DicomHeader &h = headers[std::size_t(stack.order[k])];
        auto file = loadDicomFile(h.path, &error);
        if (!file)
            return fail(h.path, error);
        auto pixels = DicomPixels::decode(*file, h, &error);
        if (!pixels)
            return fail(h.path, error);
        eightBit
            = eightBit && h.bitsAllocated == 8 && h.pixelRepresentation == 0 && h.slope == 1.0 && h.intercept == 0.0;
        pixels->convert(0, sliceVoxels, h.slope, h.intercept, vol->voxelType(),
            static_cast<char *>(vol->data()) + k * sliceVoxels * outSize);
        if (h.hasModalityLut && k == 0)
            warnings << QStringLiteral(
                "the images carry a Modality LUT, which is not applied: values are stored pixel values");
    }
    vol = narrowDicomVolume(vol, eightBit, &error);
    if (!vol)
        return fail(path, error);
    fillDicomMetadata(*vol, first, int(stack.order.size()));
    vol->markModified();
    reportProgress(options, 1.0);
    LoadResult r;
    r.path = path;
    r.volume = vol;
    r.warnings = warnings;
    for (const QString &w : warnings)
        qCWarning(lcDicom).noquote() << path << w;
    return r;
}

LoadResult readDicom(const QString &path, const LoadOptions &options)
{
    const QFileInfo fi(path);
    if (!fi.exists())
        return fail(path, QStringLiteral("no such file or folder"));
    const bool isFolderLike = fi.isDir() || fi.fileName().compare(QLatin1String("DICOMDIR"), Qt::CaseInsensitive) == 0;
    if (!isFolderLike) {
        QString why;
        auto h = readDicomHeader(path, &why);
        if (!h)
            return fail(path, why);
        if (!h->isDirectory) {
            why = dicomUnsupportedReason(*h);
            if (!why.isEmpty())
                return fail(path, why);
            return h->frames > 1 ? readDicomMultiFrame(path, *h, options) : readDicomSlices(path, { *h }, options);
        }
    }
    // Scanning takes the first fifth of the progress bar, loading the rest.
    std::function<bool(double)> scanProgress;
    if (options.progress)
        scanProgress = [&options](double p) { return options.progress(0.2 * p); };
    DicomScanReport report;
    std::vector<std::vector<DicomHeader>> headers;
    const auto series = scanDicomHeaders(path, scanProgress, &report, &headers);
    if (report.cancelled)
        return cancelled(path);
    if (series.empty())
        return fail(path, report.error);
    std::size_t pick = 0;
    if (!options.seriesId.isEmpty()) {
        auto it = std::find_if(
            series.begin(), series.end(), [&](const DicomSeriesInfo &s) { return s.id == options.seriesId; });
        if (it == series.end())
            return fail(path,
                QStringLiteral("series %1 is not here (%2 series found)").arg(options.seriesId).arg(series.size()));
        pick = std::size_t(it - series.begin());
    } else if (series.size() > 1) {
        QStringList names;
        for (const DicomSeriesInfo &s : series)
            names
                << QStringLiteral("%1 (%2 %3, %4 images)").arg(s.id, s.modality, s.seriesDescription).arg(s.sliceCount);
        return fail(path,
            QStringLiteral("%1 series found; choose one: %2").arg(series.size()).arg(names.join(QStringLiteral("; "))));
    }
    LoadOptions inner = options;
    if (options.progress)
        inner.progress = [&options](double p) { return options.progress(0.2 + 0.8 * p); };
    LoadResult r = readDicomSlices(path, headers[pick], inner);
    if (r.ok() && report.filesSkipped > 0)
        qCInfo(lcDicom) << path << report.filesSkipped << "file(s) skipped while scanning";
    return r;
}

} // namespace palpate
