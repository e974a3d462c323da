// SPDX-License-Identifier: MIT
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/io/dicomdataset.h"
#include "core/io/dicompixels.h"

#include "dcmtk/dcmdata/dctk.h"
#include "dcmtk/dcmimgle/dcmimage.h"

#include <QFile>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

namespace palpate {

struct DicomPixels::Impl
{
    std::unique_ptr<DicomImage> image;
    const void *data = nullptr;
    EP_Representation rep = EPR_Uint8;
};

DicomPixels::~DicomPixels() = default;

std::unique_ptr<DcmFileFormat> loadDicomFile(const QString &path, QString *error)
{
    ensureDicomCodecs();
    auto ff = std::make_unique<DcmFileFormat>();
    const OFCondition c = loadDicomFileFormat(*ff, path, DCM_MaxReadLength);
    if (c.bad()) {
        if (error)
            *error = QStringLiteral("not readable as DICOM (%1)").arg(QString::fromLatin1(c.text()));
        return nullptr;
    }
    return ff;
}

QString dicomUnsupportedReason(const DicomHeader &h)
{
    if (h.isDirectory)
        return QStringLiteral("this is a DICOMDIR index, not an image; open it to choose a series");
    const QString syntax = h.unsupportedSyntaxReason();
    if (!syntax.isEmpty())
        return syntax;
    if (!h.hasPixelData)
        return QStringLiteral("the file has no pixel data (%1 object, not an image)")
            .arg(h.modality.isEmpty() ? h.sopClassUid : h.modality);
    if (h.rows <= 0 || h.columns <= 0)
        return QStringLiteral("Rows/Columns missing or zero");
    if (h.samplesPerPixel != 1)
        return QStringLiteral(
            "colour images (%1, %2 samples per pixel) are not supported; Palpate loads grey-scale volumes")
            .arg(h.photometric)
            .arg(h.samplesPerPixel);
    return {};
}

std::unique_ptr<DicomPixels> DicomPixels::decode(DcmFileFormat &file, const DicomHeader &h, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return std::unique_ptr<DicomPixels>();
    };
    DcmDataset *ds = file.getDataset();
    // Uncompressed bytes shorter than Rows*Columns*Frames mean a truncated file; DicomImage would pad silently.
    DcmElement *pixel = nullptr;
    if (ds->findAndGetElement(DCM_PixelData, pixel).good() && pixel && ds->getOriginalXfer() != EXS_Unknown
        && !DcmXfer(ds->getOriginalXfer()).isEncapsulated()) {
        const std::uint64_t need = std::uint64_t(h.rows) * std::uint64_t(h.columns) * std::uint64_t(h.frames)
            * std::uint64_t(std::max(1, h.bitsAllocated)) / 8u;
        if (std::uint64_t(pixel->getLength()) < need)
            return fail(QStringLiteral("pixel data is truncated: %1 bytes present, %2 needed for %3×%4×%5 at %6 bits")
                            .arg(pixel->getLength())
                            .arg(need)
                            .arg(h.columns)
                            .arg(h.rows)
                            .arg(h.frames)
                            .arg(h.bitsAllocated));
    }
    // Rows, Columns and NumberOfFrames of a compressed file are not bounded by its length; refuse sizes no
    // scanner makes before DCMTK allocates them (64 Gi pixels).
    const std::uint64_t pixels = std::uint64_t(h.rows) * std::uint64_t(h.columns) * std::uint64_t(h.frames);
    if (pixels > (std::uint64_t(1) << 36))
        return fail(
            QStringLiteral("implausible image size %1×%2 with %3 frames").arg(h.columns).arg(h.rows).arg(h.frames));
    std::unique_ptr<DicomPixels> out(new DicomPixels);
    out->m = std::make_unique<Impl>();
    try {
        out->m->image
            = std::make_unique<DicomImage>(&file, ds->getOriginalXfer(), CIF_IgnoreModalityTransformation, 0UL, 0UL);
    } catch (const std::bad_alloc &) {
        return fail(
            QStringLiteral("not enough memory to decode %1×%2×%3 pixels").arg(h.columns).arg(h.rows).arg(h.frames));
    }
    const EI_Status st = out->m->image->getStatus();
    if (st != EIS_Normal)
        return fail(QStringLiteral("DCMTK could not decode the pixel data (%1)")
                        .arg(QString::fromLatin1(DicomImage::getString(st))));
    const DiPixel *inter = out->m->image->getInterData();
    if (!inter || !inter->getData())
        return fail(QStringLiteral("DCMTK returned no pixel values"));
    out->m->data = inter->getData();
    out->m->rep = inter->getRepresentation();
    out->m_count = inter->getCount();
    const std::size_t need = std::size_t(h.rows) * std::size_t(h.columns) * std::size_t(h.frames);
    if (out->m_count < need)
        return fail(QStringLiteral("decoded %1 pixel values, %2 expected (%3 frame(s) of %4×%5)")
                        .arg(out->m_count)
                        .arg(need)
                        .arg(h.frames)
                        .arg(h.columns)
                        .arg(h.rows));
    return out;
}

namespace {

template<typename Out, typename Src>
void convertRun(const Src *src, std::size_t n, double slope, double intercept, Out *out)
{
    if constexpr (std::is_floating_point_v<Out>) {
        for (std::size_t i = 0; i < n; ++i)
            out[i] = Out(double(src[i]) * slope + intercept);
    } else {
        constexpr double lo = double(std::numeric_limits<Out>::lowest());
        constexpr double hi = double(std::numeric_limits<Out>::max());
        for (std::size_t i = 0; i < n; ++i)
            out[i] = Out(std::clamp(std::round(double(src[i]) * slope + intercept), lo, hi));
    }
}

template<typename Out>
void convertAs(const void *data, EP_Representation rep, std::size_t offset, std::size_t n, double slope,
    double intercept, Out *out)
{
    switch (rep) {
    case EPR_Uint8:
        return convertRun(static_cast<const Uint8 *>(data) + offset, n, slope, intercept, out);
    case EPR_Sint8:
        return convertRun(static_cast<const Sint8 *>(data) + offset, n, slope, intercept, out);
    case EPR_Uint16:
        return convertRun(static_cast<const Uint16 *>(data) + offset, n, slope, intercept, out);
    case EPR_Sint16:
        return convertRun(static_cast<const Sint16 *>(data) + offset, n, slope, intercept, out);
    case EPR_Uint32:
        return convertRun(static_cast<const Uint32 *>(data) + offset, n, slope, intercept, out);
    case EPR_Sint32:
        return convertRun(static_cast<const Sint32 *>(data) + offset, n, slope, intercept, out);
    }
}

} // namespace

void DicomPixels::convert(
    std::size_t offset, std::size_t n, double slope, double intercept, VoxelType outType, void *out) const
{
    Q_ASSERT(offset + n <= m_count);
    if (outType == VoxelType::Float32)
        convertAs(m->data, m->rep, offset, n, slope, intercept, static_cast<float *>(out));
    else
        convertAs(m->data, m->rep, offset, n, slope, intercept, static_cast<std::int32_t *>(out));
}

bool dicomNeedsFloat(const std::vector<double> &slopes, const std::vector<double> &intercepts)
{
    auto integral = [](double v) { return std::abs(v - std::round(v)) < 1e-6; };
    for (std::size_t i = 0; i < slopes.size(); ++i) {
        if (!integral(slopes[i]) || std::abs(slopes[i] - slopes.front()) > 1e-9)
            return true;
    }
    return !std::all_of(intercepts.begin(), intercepts.end(), integral);
}

VolumePtr narrowDicomVolume(VolumePtr v, bool eightBit, QString *error)
{
    if (!v || v->voxelType() != VoxelType::Int32)
        return v;
    const std::int32_t *src = v->dataAs<std::int32_t>();
    const auto [lo, hi] = std::minmax_element(src, src + v->voxelCount());
    VoxelType type = VoxelType::Int32;
    if (eightBit && *lo >= 0 && *hi <= 255)
        type = VoxelType::UInt8;
    else if (*lo >= -32768 && *hi <= 32767)
        type = VoxelType::Int16;
    else if (*lo >= 0 && *hi <= 65535)
        type = VoxelType::UInt16;
    if (type == VoxelType::Int32)
        return v;
    VolumePtr n = Volume::create(v->geometry(), type, error);
    if (!n)
        return nullptr;
    n->metadata = v->metadata;
    dispatchVoxelType(type, [&](auto t) {
        using T = decltype(t);
        T *dst = n->dataAs<T>();
        for (std::int64_t i = 0; i < v->voxelCount(); ++i)
            dst[i] = T(src[i]);
    });
    return n;
}

void fillDicomMetadata(Volume &v, const DicomHeader &h, int images)
{
    auto put = [&v](const char *key, const QString &value) {
        if (!value.isEmpty())
            v.metadata.insert(QString::fromLatin1(key), value);
    };
    put("Format", QStringLiteral("DICOM"));
    put("Modality", h.modality);
    put("PatientName", h.patientName);
    put("PatientID", h.patientId);
    put("StudyDate", h.studyDate);
    put("StudyDescription", h.studyDescription);
    put("SeriesDescription", h.seriesDescription);
    put("SeriesInstanceUID", h.seriesInstanceUid);
    put("SeriesNumber", h.seriesNumber ? QString::number(h.seriesNumber) : QString());
    put("Manufacturer", h.manufacturer);
    put("PhotometricInterpretation", h.photometric);
    put("TransferSyntaxUID", h.transferSyntaxUid);
    put("WindowCenter", h.windowCenter);
    put("WindowWidth", h.windowWidth);
    put("RescaleSlope", QString::number(h.slope, 'g', 10));
    put("RescaleIntercept", QString::number(h.intercept, 'g', 10));
    put("Images", QString::number(images));
    if (h.sliceThickness > 0.0)
        put("SliceThickness", QString::number(h.sliceThickness, 'g', 10));
    if (h.modality == u"CT")
        put("Units", QStringLiteral("HU"));
    else if (!h.doseUnits.isEmpty())
        put("Units", h.doseUnits);
}

} // namespace palpate
