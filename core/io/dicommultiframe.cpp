// SPDX-License-Identifier: MIT
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/io/allocationlimit.h"
#include "core/io/dicomdataset.h"
#include "core/io/dicompixels.h"
#include "core/io/dicomreader.h"
#include "core/io/dicomstack.h"

#include "dcmtk/dcmdata/dctk.h"

#include <QFileInfo>
#include <QLoggingCategory>

#include <cmath>

namespace palpate {

Q_LOGGING_CATEGORY(lcDicomMf, "palpate.io.dicom.multiframe")

namespace {

struct FrameGeometry
{
    std::vector<glm::dvec3> positions;
    std::vector<double> slopes;
    std::vector<double> intercepts;
    std::array<double, 6> orientation { 1, 0, 0, 0, 1, 0 };
    std::optional<glm::dvec2> pixelSpacing;
    QStringList warnings;
    QString error;
};

glm::dvec3 normalOf(const std::array<double, 6> &o)
{
    return glm::normalize(glm::cross(glm::dvec3(o[0], o[1], o[2]), glm::dvec3(o[3], o[4], o[5])));
}

// Enhanced CT/MR/PET: geometry and rescale per frame, shared values as defaults (PS3.3 C.7.6.16).
void enhancedFrames(DcmDataset *ds, const DicomHeader &h, FrameGeometry &fg)
{
    DcmItem *shared = dicomSequenceItem(ds, DCM_SharedFunctionalGroupsSequence, 0);
    std::optional<std::array<double, 6>> firstIop;
    for (int f = 0; f < h.frames; ++f) {
        DcmItem *pf = dicomSequenceItem(ds, DCM_PerFrameFunctionalGroupsSequence, unsigned(f));
        if (!pf) {
            fg.error
                = QStringLiteral("PerFrameFunctionalGroupsSequence has fewer items than the %1 frames").arg(h.frames);
            return;
        }
        const auto pos = functionalGroupVector<3>(pf, shared, DCM_PlanePositionSequence, DCM_ImagePositionPatient);
        const auto iop
            = functionalGroupVector<6>(pf, shared, DCM_PlaneOrientationSequence, DCM_ImageOrientationPatient);
        if (!pos || !iop) {
            fg.error = QStringLiteral("frame %1 has no PlanePosition/PlaneOrientation functional group").arg(f + 1);
            return;
        }
        if (!firstIop)
            firstIop = iop;
        for (int i = 0; i < 6; ++i) {
            if (std::abs((*iop)[std::size_t(i)] - (*firstIop)[std::size_t(i)]) > 1e-3) {
                fg.error = QStringLiteral(
                    "frames have different orientations (frame %1 differs from frame 1): not one volume")
                               .arg(f + 1);
                return;
            }
        }
        fg.positions.push_back(glm::dvec3((*pos)[0], (*pos)[1], (*pos)[2]));
        const auto slope = functionalGroupVector<1>(pf, shared, DCM_PixelValueTransformationSequence, DCM_RescaleSlope);
        const auto inter
            = functionalGroupVector<1>(pf, shared, DCM_PixelValueTransformationSequence, DCM_RescaleIntercept);
        fg.slopes.push_back(slope && (*slope)[0] != 0.0 ? (*slope)[0] : h.slope);
        fg.intercepts.push_back(inter ? (*inter)[0] : h.intercept);
        if (!fg.pixelSpacing) {
            if (auto ps = functionalGroupVector<2>(pf, shared, DCM_PixelMeasuresSequence, DCM_PixelSpacing);
                ps && (*ps)[0] > 0 && (*ps)[1] > 0)
                fg.pixelSpacing = glm::dvec2((*ps)[0], (*ps)[1]);
        }
    }
    fg.orientation = *firstIop;
}

FrameGeometry frameGeometry(DcmDataset *ds, const DicomHeader &h)
{
    FrameGeometry fg;
    fg.pixelSpacing = h.pixelSpacing;
    if (h.hasPerFrameGroups) {
        enhancedFrames(ds, h, fg);
        return fg;
    }
    if (h.orientation)
        fg.orientation = *h.orientation;
    const glm::dvec3 n = normalOf(fg.orientation);
    const glm::dvec3 ipp = h.position.value_or(glm::dvec3(0.0));
    // RT Dose: doses are stored scaled by DoseGridScaling, unless a RescaleSlope says otherwise.
    const double slope = h.doseGridScaling > 0.0 && h.slope == 1.0 ? h.doseGridScaling : h.slope;
    if (h.gridFrameOffsets.size() == std::size_t(h.frames) && h.position) {
        // Offsets are along the normal: relative to IPP when the first is 0 (type a), otherwise absolute with
        // the first equal to the IPP's coordinate (type b). Either way offset - offset[0] is the distance from IPP.
        for (double off : h.gridFrameOffsets)
            fg.positions.push_back(ipp + n * (off - h.gridFrameOffsets.front()));
    } else {
        const double step
            = h.spacingBetweenSlices > 0 ? h.spacingBetweenSlices : (h.sliceThickness > 0 ? h.sliceThickness : 1.0);
        if (!h.gridFrameOffsets.empty())
            fg.warnings << QStringLiteral("GridFrameOffsetVector has %1 values for %2 frames: ignored")
                               .arg(h.gridFrameOffsets.size())
                               .arg(h.frames);
        fg.warnings << QStringLiteral(
            "the %1 frames carry no positions: stacked %2 mm apart (SpacingBetweenSlices/SliceThickness)")
                           .arg(h.frames)
                           .arg(step);
        for (int f = 0; f < h.frames; ++f)
            fg.positions.push_back(ipp + n * (step * f));
    }
    fg.slopes.assign(std::size_t(h.frames), slope);
    fg.intercepts.assign(std::size_t(h.frames), h.intercept);
    return fg;
}

} // namespace

LoadResult readDicomMultiFrame(const QString &path, const DicomHeader &scanned, const LoadOptions &options)
{
    QString error;
    if (options.progress && !options.progress(0.0)) {
        LoadResult r = LoadResult::failure(path, QStringLiteral("loading cancelled"));
        r.cancelled = true;
        return r;
    }
    auto file = loadDicomFile(path, &error);
    if (!file)
        return LoadResult::failure(path, error);
    DicomHeader h = scanned;
    fillDicomHeader(file->getDataset(), file->getMetaInfo(), h);
    if (const QString why = dicomUnsupportedReason(h); !why.isEmpty())
        return LoadResult::failure(path, why);

    // NumberOfFrames sizes per-frame tables before any pixel is decoded: every frame takes at least a byte of
    // the file (an item header when compressed), and the volume must fit in memory.
    const qint64 fileBytes = QFileInfo(path).size();
    if (h.frames > fileBytes)
        return LoadResult::failure(path,
            QStringLiteral("NumberOfFrames %1 is more than a %2-byte file can hold").arg(h.frames).arg(fileBytes));
    if (const QString why = checkVolumeAllocation(std::int64_t(h.rows) * h.columns * h.frames * 4,
            QStringLiteral("%1 frames of %2×%3").arg(h.frames).arg(h.columns).arg(h.rows));
        !why.isEmpty())
        return LoadResult::failure(path, why);
    FrameGeometry fg = frameGeometry(file->getDataset(), h);
    if (!fg.error.isEmpty())
        return LoadResult::failure(path, fg.error);
    std::vector<int> instances(static_cast<std::size_t>(h.frames));
    for (int f = 0; f < h.frames; ++f)
        instances[std::size_t(f)] = f;
    DicomStack stack = sortDicomStack(fg.positions, fg.orientation, instances, 1.0);
    QStringList warnings = fg.warnings + stack.warnings;

    VolumeGeometry g;
    g.dims = glm::ivec3(h.columns, h.rows, int(stack.order.size()));
    const glm::dvec2 ps = fg.pixelSpacing.value_or(glm::dvec2(1.0));
    if (!fg.pixelSpacing)
        warnings << QStringLiteral("no PixelSpacing: assuming 1 mm pixels");
    g.spacing = glm::dvec3(ps.y, ps.x, stack.sliceSpacing > 0 ? stack.sliceSpacing : 1.0);
    g.origin = stack.origin;
    g.direction = stack.direction;

    std::vector<double> slopes, intercepts;
    for (int f : stack.order) {
        slopes.push_back(fg.slopes[std::size_t(f)]);
        intercepts.push_back(fg.intercepts[std::size_t(f)]);
    }
    const bool useFloat = dicomNeedsFloat(slopes, intercepts);
    auto pixels = DicomPixels::decode(*file, h, &error);
    if (!pixels)
        return LoadResult::failure(path, error);
    if (options.progress && !options.progress(0.5)) {
        LoadResult r = LoadResult::failure(path, QStringLiteral("loading cancelled"));
        r.cancelled = true;
        return r;
    }
    VolumePtr vol = Volume::create(g, useFloat ? VoxelType::Float32 : VoxelType::Int32, &error);
    if (!vol)
        return LoadResult::failure(path, error);
    const std::size_t frameVoxels = std::size_t(h.columns) * std::size_t(h.rows);
    const std::size_t outSize = voxelTypeSize(vol->voxelType());
    for (std::size_t k = 0; k < stack.order.size(); ++k) {
        const std::size_t f = std::size_t(stack.order[k]);
        pixels->convert(f * frameVoxels, frameVoxels, slopes[k], intercepts[k], vol->voxelType(),
            static_cast<char *>(vol->data()) + k * frameVoxels * outSize);
    }
    const bool eightBit = h.bitsAllocated == 8 && h.pixelRepresentation == 0 && !useFloat && slopes.front() == 1.0
        && intercepts.front() == 0.0;
    vol = narrowDicomVolume(vol, eightBit, &error);
    if (!vol)
        return LoadResult::failure(path, error);
    fillDicomMetadata(*vol, h, h.frames);
    if (h.doseGridScaling > 0.0)
        vol->metadata.insert(QStringLiteral("DoseGridScaling"), QString::number(h.doseGridScaling, 'g', 10));
    vol->markModified();
    if (options.progress)
        options.progress(1.0);
    return LoadResult::success(path, vol, warnings, lcDicomMf());
}

} // namespace palpate
