// SPDX-License-Identifier: MIT
#include "core/io/niftireader.h"

#include "core/io/allocationlimit.h"
#include "core/io/geometryfrommatrix.h"

#include <nifti2_io.h>

#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>

namespace palpate {

Q_LOGGING_CATEGORY(lcNifti, "palpate.io.nifti", QtInfoMsg)

namespace {

void quietNifti()
{
    // nifticlib prints its own diagnostics to stderr at level 1; we report in words instead.
    static const bool once = [] {
        nifti_set_debug_level(0);
        return true;
    }();
    (void)once;
}

struct NimDeleter
{
    void operator()(nifti_image *n) const { nifti_image_free(n); }
};
using NimPtr = std::unique_ptr<nifti_image, NimDeleter>;

std::optional<VoxelType> volumeTypeFor(int datatype, bool *lossy)
{
    *lossy = false;
    switch (datatype) {
    case NIFTI_TYPE_UINT8:
        return VoxelType::UInt8;
    case NIFTI_TYPE_INT8:
        return VoxelType::Int8;
    case NIFTI_TYPE_UINT16:
        return VoxelType::UInt16;
    case NIFTI_TYPE_INT16:
        return VoxelType::Int16;
    case NIFTI_TYPE_UINT32:
        return VoxelType::UInt32;
    case NIFTI_TYPE_INT32:
        return VoxelType::Int32;
    case NIFTI_TYPE_FLOAT32:
        return VoxelType::Float32;
    case NIFTI_TYPE_FLOAT64:
    case NIFTI_TYPE_INT64:
    case NIFTI_TYPE_UINT64:
        *lossy = true;
        return VoxelType::Float32;
    default:
        return std::nullopt;
    }
}

template<typename Out> void copyValues(const nifti_image *nim, std::int64_t n, double slope, double inter, Out *out)
{
    auto run = [&](const auto *src) {
        for (std::int64_t i = 0; i < n; ++i)
            out[i] = Out(double(src[i]) * slope + inter);
    };
    switch (nim->datatype) {
    case NIFTI_TYPE_UINT8:
        return run(static_cast<const std::uint8_t *>(nim->data));
    case NIFTI_TYPE_INT8:
        return run(static_cast<const std::int8_t *>(nim->data));
    case NIFTI_TYPE_UINT16:
        return run(static_cast<const std::uint16_t *>(nim->data));
    case NIFTI_TYPE_INT16:
        return run(static_cast<const std::int16_t *>(nim->data));
    case NIFTI_TYPE_UINT32:
        return run(static_cast<const std::uint32_t *>(nim->data));
    case NIFTI_TYPE_INT32:
        return run(static_cast<const std::int32_t *>(nim->data));
    case NIFTI_TYPE_FLOAT32:
        return run(static_cast<const float *>(nim->data));
    case NIFTI_TYPE_FLOAT64:
        return run(static_cast<const double *>(nim->data));
    case NIFTI_TYPE_INT64:
        return run(static_cast<const std::int64_t *>(nim->data));
    case NIFTI_TYPE_UINT64:
        return run(static_cast<const std::uint64_t *>(nim->data));
    default:
        break;
    }
}

} // namespace

bool looksLikeNifti(const QString &path)
{
    const QString lower = path.toLower();
    if (lower.endsWith(u".nii") || lower.endsWith(u".nii.gz") || lower.endsWith(u".hdr") || lower.endsWith(u".hdr.gz"))
        return true;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray head = f.read(4);
    if (head.size() < 4)
        return false;
    std::int32_t v = 0;
    std::memcpy(&v, head.constData(), 4);
    const std::int32_t swapped = std::int32_t(__builtin_bswap32(std::uint32_t(v)));
    return v == 348 || v == 540 || swapped == 348 || swapped == 540;
}

LoadResult readNifti(const QString &path, const LoadOptions &options)
{
    quietNifti();
    if (!QFileInfo::exists(path))
        return LoadResult::failure(path, QStringLiteral("no such file"));
    const QByteArray name = QFile::encodeName(path);
    NimPtr nim(nifti_image_read(name.constData(), 0)); // header only: sizes are checked before any allocation
    if (!nim)
        return LoadResult::failure(
            path, QStringLiteral("not a readable NIfTI-1/NIfTI-2 header (or the .img of a .hdr is missing)"));
    if (nim->ndim < 1 || nim->ndim > 7 || nim->nx < 1 || nim->ny < 1 || nim->nz < 1)
        return LoadResult::failure(path,
            QStringLiteral("inconsistent dimensions in the header (dim = %1 %2 %3 %4)")
                .arg(nim->ndim)
                .arg(nim->nx)
                .arg(nim->ny)
                .arg(nim->nz));
    if (nim->nx > std::numeric_limits<int>::max() || nim->ny > std::numeric_limits<int>::max()
        || nim->nz > std::numeric_limits<int>::max())
        return LoadResult::failure(
            path, QStringLiteral("dimensions %1×%2×%3 are too large").arg(nim->nx).arg(nim->ny).arg(nim->nz));
    bool lossy = false;
    const auto type = volumeTypeFor(nim->datatype, &lossy);
    if (!type)
        return LoadResult::failure(path,
            QStringLiteral("NIfTI datatype %1 (%2) is not supported: Palpate loads scalar volumes")
                .arg(nim->datatype)
                .arg(QString::fromLatin1(nifti_datatype_string(nim->datatype))));
    QStringList warnings;
    const glm::ivec3 dims(int(nim->nx), int(nim->ny), int(nim->nz));
    auto overflows = [&] {
        return LoadResult::failure(path,
            QStringLiteral("the header's size %1×%2×%3 × %4×%5×%6×%7 volumes overflows")
                .arg(dims.x)
                .arg(dims.y)
                .arg(dims.z)
                .arg(nim->nt)
                .arg(nim->nu)
                .arg(nim->nv)
                .arg(nim->nw));
    };
    // Every product checked: the 4th to 7th dimensions are 64-bit in NIfTI-2 and the header may hold anything.
    std::int64_t extra = 1;
    for (std::int64_t d : { nim->nt, nim->nu, nim->nv, nim->nw })
        if (__builtin_mul_overflow(extra, std::max<std::int64_t>(1, d), &extra))
            return overflows();
    if (extra > 1)
        warnings << QStringLiteral("the file holds %1 volumes (4D/5D); loading the first").arg(extra);
    const std::int64_t volumeBytes = Volume::requiredBytes(dims, VoxelType::UInt8);
    std::int64_t fileBytes = 0;
    if (volumeBytes < 0 || nim->nbyper <= 0 || __builtin_mul_overflow(volumeBytes, extra, &fileBytes)
        || __builtin_mul_overflow(fileBytes, std::int64_t(nim->nbyper), &fileBytes))
        return overflows();
    // nifticlib allocates every volume of the file at once, before reading.
    if (const QString why = checkVolumeAllocation(fileBytes,
            QStringLiteral("the NIfTI image data (%1×%2×%3%4, %5 bytes per voxel)")
                .arg(dims.x)
                .arg(dims.y)
                .arg(dims.z)
                .arg(extra > 1 ? QStringLiteral("×%1").arg(extra) : QString())
                .arg(nim->nbyper));
        !why.isEmpty())
        return LoadResult::failure(path, why);
    // An uncompressed image must be at least as long as the header says; a gzip stream at least long enough to
    // expand that far (nifticlib finds the short read, but only after allocating).
    if (nim->iname && nifti_is_gzfile(nim->iname)) {
        const std::int64_t have = nifti_get_filesize(nim->iname);
        if (have < 0 || !deflateCanHold(have, nim->iname_offset + fileBytes))
            return LoadResult::failure(path,
                QStringLiteral(
                    "the compressed file %1 (%2 bytes) cannot hold the %3 bytes of image data the header declares")
                    .arg(QString::fromLocal8Bit(nim->iname))
                    .arg(have)
                    .arg(fileBytes));
    } else if (nim->iname) {
        const std::int64_t have = nifti_get_filesize(nim->iname);
        if (have < 0)
            return LoadResult::failure(
                path, QStringLiteral("the image file %1 is missing").arg(QString::fromLocal8Bit(nim->iname)));
        if (have < nim->iname_offset + fileBytes)
            return LoadResult::failure(path,
                QStringLiteral("truncated: the image data needs %1 bytes after offset %2, the file has %3")
                    .arg(fileBytes)
                    .arg(nim->iname_offset)
                    .arg(have));
    }
    if (options.progress && !options.progress(0.0)) {
        LoadResult r = LoadResult::failure(path, QStringLiteral("loading cancelled"));
        r.cancelled = true;
        return r;
    }
    if (nifti_image_load(nim.get()) != 0 || !nim->data)
        return LoadResult::failure(
            path, QStringLiteral("the image data could not be read (truncated or corrupt compressed stream)"));

    // sform first (it may hold an affine registration), then qform, then plain pixdim as old Analyze files do.
    nifti_dmat44 m {};
    QString source;
    if (nim->sform_code > 0) {
        m = nim->sto_xyz;
        source = QStringLiteral("sform");
    } else if (nim->qform_code > 0) {
        m = nim->qto_xyz;
        source = QStringLiteral("qform");
    } else {
        const double px[3] = { nim->dx, nim->dy, nim->dz };
        for (int r = 0; r < 4; ++r)
            for (int c = 0; c < 4; ++c)
                m.m[r][c] = r == c ? (r < 3 ? (px[r] > 0 ? px[r] : 1.0) : 1.0) : 0.0;
        source = QStringLiteral("pixdim");
        warnings << QStringLiteral("no qform/sform: orientation unknown, axes taken as RAS with pixdim spacing");
    }
    glm::dmat4 ras(1.0);
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            ras[c][r] = m.m[r][c];
    VolumeGeometry g;
    g.dims = dims;
    QString why;
    if (!geometryFromRasAffine(ras, g, &warnings, &why))
        return LoadResult::failure(path, why);

    const bool scales
        = nim->scl_slope != 0.0 && std::isfinite(nim->scl_slope) && (nim->scl_slope != 1.0 || nim->scl_inter != 0.0);
    const VoxelType outType = scales ? VoxelType::Float32 : *type;
    VolumePtr vol = Volume::create(g, outType, &why);
    if (!vol)
        return LoadResult::failure(path, why);
    const double slope = scales ? nim->scl_slope : 1.0;
    const double inter = scales && std::isfinite(nim->scl_inter) ? nim->scl_inter : 0.0;
    dispatchVoxelType(
        outType, [&](auto t) { copyValues(nim.get(), vol->voxelCount(), slope, inter, vol->dataAs<decltype(t)>()); });
    if (lossy)
        warnings << QStringLiteral("%1 voxels converted to float32")
                        .arg(QString::fromLatin1(nifti_datatype_string(nim->datatype)));
    vol->metadata.insert(QStringLiteral("Format"),
        nim->nifti_type >= NIFTI_FTYPE_NIFTI2_1 ? QStringLiteral("NIfTI-2") : QStringLiteral("NIfTI-1"));
    vol->metadata.insert(QStringLiteral("NIfTI geometry"), source);
    if (nim->descrip[0])
        vol->metadata.insert(QStringLiteral("Description"),
            QString::fromLatin1(nim->descrip, int(qstrnlen(nim->descrip, sizeof nim->descrip))));
    if (scales)
        vol->metadata.insert(QStringLiteral("Scaling"), QStringLiteral("%1 * stored + %2").arg(slope).arg(inter));
    vol->markModified();
    if (options.progress)
        options.progress(1.0);
    return LoadResult::success(path, vol, warnings, lcNifti());
}

} // namespace palpate
