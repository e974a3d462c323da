// SPDX-License-Identifier: MIT
#include "core/io/nrrdreader.h"

#include "core/io/allocationlimit.h"
#include "core/io/geometryfrommatrix.h"

#include <teem/nrrd.h>

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>

#include <cmath>
#include <memory>

namespace palpate {

Q_LOGGING_CATEGORY(lcNrrd, "palpate.io.nrrd", QtInfoMsg)

namespace {

void quietTeem()
{
    static const bool once = [] {
        nrrdStateVerboseIO = 0; // teem prints progress and diagnostics to stderr otherwise
        return true;
    }();
    (void)once;
}

struct NrrdDeleter
{
    void operator()(Nrrd *n) const { nrrdNuke(n); }
};
struct IoDeleter
{
    void operator()(NrrdIoState *n) const { nrrdIoStateNix(n); }
};

QString teemError()
{
    char *err = biffGetDone(NRRD);
    QString s = err ? QString::fromLocal8Bit(err).trimmed() : QStringLiteral("unknown teem error");
    free(err);
    // teem's biff messages are a call stack, innermost last; the last line is the one a user can act on.
    const QStringList lines = s.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    return lines.isEmpty() ? s : lines.last().trimmed();
}

std::optional<VoxelType> volumeTypeFor(int t, bool *lossy)
{
    *lossy = false;
    switch (t) {
    case nrrdTypeChar:
        return VoxelType::Int8;
    case nrrdTypeUChar:
        return VoxelType::UInt8;
    case nrrdTypeShort:
        return VoxelType::Int16;
    case nrrdTypeUShort:
        return VoxelType::UInt16;
    case nrrdTypeInt:
        return VoxelType::Int32;
    case nrrdTypeUInt:
        return VoxelType::UInt32;
    case nrrdTypeFloat:
        return VoxelType::Float32;
    case nrrdTypeLLong:
    case nrrdTypeULLong:
    case nrrdTypeDouble:
        *lossy = true;
        return VoxelType::Float32;
    default:
        return std::nullopt;
    }
}

// Bytes of the attached header: teem reads lines up to the first empty one.
qint64 attachedHeaderLength(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return -1;
    const QByteArray head = f.read(1 << 20);
    const qsizetype lf = head.indexOf("\n\n");
    const qsizetype crlf = head.indexOf("\r\n\r\n");
    if (lf < 0 && crlf < 0)
        return -1;
    if (crlf >= 0 && (lf < 0 || crlf < lf))
        return crlf + 4;
    return lf + 2;
}

} // namespace

bool looksLikeNrrd(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) && f.read(7) == "NRRD000";
}

bool hasNrrdMagicLine(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        return false;
    const QByteArray head = f.read(9);
    return head.size() == 9 && head.startsWith("NRRD000") && head[7] >= '1' && head[7] <= '5'
        && (head[8] == '\n' || head[8] == '\r');
}

LoadResult readNrrd(const QString &path, const LoadOptions &options)
{
    quietTeem();
    if (!QFileInfo::exists(path))
        return LoadResult::failure(path, QStringLiteral("no such file"));
    if (!looksLikeNrrd(path))
        return LoadResult::failure(path, QStringLiteral("not a NRRD file (no NRRD000X magic)"));
    if (!hasNrrdMagicLine(path))
        return LoadResult::failure(
            path, QStringLiteral("not a NRRD file this reader knows (the first line must be NRRD0001 to NRRD0005)"));
    const QByteArray name = QFile::encodeName(path);

    // Header first (skipData), so the sizes are checked before teem allocates or reads anything.
    std::unique_ptr<Nrrd, NrrdDeleter> head(nrrdNew());
    std::unique_ptr<NrrdIoState, IoDeleter> nio(nrrdIoStateNew());
    nrrdIoStateSet(nio.get(), nrrdIoStateSkipData, AIR_TRUE);
    if (nrrdLoad(head.get(), name.constData(), nio.get()))
        return LoadResult::failure(path, QStringLiteral("invalid NRRD header: %1").arg(teemError()));
    const unsigned dim = head->dim;
    if (dim < 2 || dim > 4)
        return LoadResult::failure(
            path, QStringLiteral("%1-dimensional NRRD: Palpate loads 2D or 3D scalar images").arg(dim));
    unsigned first = 0;
    if (dim == 4) {
        if (head->axis[0].size != 1)
            return LoadResult::failure(path,
                QStringLiteral("NRRD with %1 components per voxel (a vector or 4D image) is not supported")
                    .arg(head->axis[0].size));
        first = 1;
    }
    bool lossy = false;
    const auto type = volumeTypeFor(head->type, &lossy);
    if (!type)
        return LoadResult::failure(path,
            QStringLiteral("NRRD type %1 is not supported").arg(QString::fromLatin1(airEnumStr(nrrdType, head->type))));
    glm::ivec3 dims(1);
    for (unsigned a = first; a < dim; ++a) {
        if (head->axis[a].size < 1 || head->axis[a].size > size_t(std::numeric_limits<int>::max()))
            return LoadResult::failure(path, QStringLiteral("axis %1 has an invalid size").arg(a));
        dims[int(a - first)] = int(head->axis[a].size);
    }
    const std::int64_t voxels = Volume::requiredBytes(dims, VoxelType::UInt8);
    const std::int64_t bytes = voxels < 0 ? -1 : voxels * std::int64_t(nrrdTypeSize[head->type]);
    if (voxels < 0 || bytes < 0)
        return LoadResult::failure(path, QStringLiteral("sizes %1×%2×%3 overflow").arg(dims.x).arg(dims.y).arg(dims.z));
    // teem allocates the whole array before it reads a byte: refuse what memory cannot hold, then sizes the data
    // cannot fill (a short raw file, a gzip stream too small to expand that far, a device or pipe as data file).
    if (const QString why = checkVolumeAllocation(bytes,
            QStringLiteral("the NRRD array (%1×%2×%3 %4)")
                .arg(dims.x)
                .arg(dims.y)
                .arg(dims.z)
                .arg(QString::fromLatin1(airEnumStr(nrrdType, head->type))));
        !why.isEmpty())
        return LoadResult::failure(path, why);
    if (nio->dataFNArr && nio->dataFNArr->len <= 1) {
        QString dataPath = path;
        qint64 offset = attachedHeaderLength(path);
        if (nio->dataFNArr->len == 1 && nio->dataFN[0]) {
            dataPath = QString::fromLocal8Bit(nio->dataFN[0]);
            if (QFileInfo(dataPath).isRelative())
                dataPath = QFileInfo(path).absoluteDir().filePath(dataPath);
            offset = 0;
        }
        const QFileInfo dataInfo(dataPath);
        if (!dataInfo.isFile())
            return LoadResult::failure(
                path, QStringLiteral("the data file %1 is missing or not a regular file").arg(dataPath));
        const qint64 have = dataInfo.size() - std::max<qint64>(0, offset) - std::max<long>(0, nio->byteSkip);
        if (nio->encoding == nrrdEncodingRaw && nio->byteSkip >= 0 && nio->lineSkip == 0 && offset >= 0 && have < bytes)
            return LoadResult::failure(path,
                QStringLiteral("truncated: %1 data bytes in %2, the header needs %3")
                    .arg(std::max<qint64>(0, have))
                    .arg(dataPath)
                    .arg(bytes));
        if (nio->encoding == nrrdEncodingGzip && !deflateCanHold(dataInfo.size(), bytes))
            return LoadResult::failure(path,
                QStringLiteral("the gzip data in %1 (%2 bytes) cannot expand to the %3 bytes the header declares")
                    .arg(dataPath)
                    .arg(dataInfo.size())
                    .arg(bytes));
        // Text encodings spend at least two characters per value ("0 ") or per byte (hex).
        if ((nio->encoding == nrrdEncodingAscii && voxels > (dataInfo.size() + 1) / 2)
            || (nio->encoding == nrrdEncodingHex && bytes > dataInfo.size() / 2))
            return LoadResult::failure(path,
                QStringLiteral("truncated: %1 holds %2 bytes of text, too few for the %3 values the header declares")
                    .arg(dataPath)
                    .arg(dataInfo.size())
                    .arg(voxels));
    }
    if (options.progress && !options.progress(0.0)) {
        LoadResult r = LoadResult::failure(path, QStringLiteral("loading cancelled"));
        r.cancelled = true;
        return r;
    }
    std::unique_ptr<Nrrd, NrrdDeleter> n(nrrdNew());
    if (nrrdLoad(n.get(), name.constData(), nullptr))
        return LoadResult::failure(path, QStringLiteral("NRRD data could not be read: %1").arg(teemError()));

    QStringList warnings;
    VolumeGeometry g;
    g.dims = dims;
    glm::dmat4 affine(1.0);
    bool ras = false;
    if (n->spaceDim == 3 || n->space != nrrdSpaceUnknown) {
        switch (n->space) {
        case nrrdSpaceRightAnteriorSuperior:
            ras = true;
            break;
        case nrrdSpaceLeftPosteriorSuperior:
            break;
        case nrrdSpaceLeftAnteriorSuperior:
            break; // handled below: y flips
        case nrrdSpaceScannerXYZ:
            break; // DICOM scanner coordinates are LPS
        default:
            warnings << QStringLiteral("space \"%1\" is not an anatomical space: taken as LPS")
                            .arg(QString::fromLatin1(airEnumStr(nrrdSpace, n->space)));
        }
        for (unsigned a = first; a < dim; ++a) {
            const double *d = n->axis[a].spaceDirection;
            if (!std::isfinite(d[0]) || !std::isfinite(d[1]) || !std::isfinite(d[2])) {
                const double s = std::isfinite(n->axis[a].spacing) && n->axis[a].spacing > 0 ? n->axis[a].spacing : 1.0;
                affine[int(a - first)] = glm::dvec4(0.0);
                affine[int(a - first)][int(a - first)] = s;
                continue;
            }
            affine[int(a - first)] = glm::dvec4(d[0], d[1], d[2], 0.0);
        }
        if (dim - first == 2)
            affine[2] = glm::dvec4(glm::normalize(glm::cross(glm::dvec3(affine[0]), glm::dvec3(affine[1]))), 0.0);
        const double *o = n->spaceOrigin;
        affine[3] = glm::dvec4(
            std::isfinite(o[0]) ? o[0] : 0.0, std::isfinite(o[1]) ? o[1] : 0.0, std::isfinite(o[2]) ? o[2] : 0.0, 1.0);
        if (n->space == nrrdSpaceLeftAnteriorSuperior)
            affine = glm::dmat4(glm::dvec4(1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0),
                         glm::dvec4(0, 0, 0, 1))
                * affine;
    } else {
        // Old-style "spacings": no orientation, axis-aligned in LPS.
        for (unsigned a = first; a < dim; ++a) {
            const double s = n->axis[a].spacing;
            affine[int(a - first)][int(a - first)] = std::isfinite(s) && s > 0 ? s : 1.0;
        }
    }
    QString why;
    if (!(ras ? geometryFromRasAffine(affine, g, &warnings, &why) : geometryFromLpsAffine(affine, g, &warnings, &why)))
        return LoadResult::failure(path, why);
    VolumePtr vol = Volume::create(g, *type, &why);
    if (!vol)
        return LoadResult::failure(path, why);
    const std::int64_t count = vol->voxelCount();
    dispatchVoxelType(*type, [&](auto t) {
        using T = decltype(t);
        T *dst = vol->dataAs<T>();
        if (!lossy) {
            std::memcpy(dst, n->data, std::size_t(count) * sizeof(T));
            return;
        }
        for (std::int64_t i = 0; i < count; ++i)
            dst[i] = T(nrrdDLookup[n->type](n->data, size_t(i)));
    });
    if (lossy)
        warnings
            << QStringLiteral("%1 voxels converted to float32").arg(QString::fromLatin1(airEnumStr(nrrdType, n->type)));
    vol->metadata.insert(QStringLiteral("Format"), QStringLiteral("NRRD"));
    for (unsigned i = 0; i < nrrdKeyValueSize(n.get()); ++i) {
        char *key = nullptr;
        char *value = nullptr;
        nrrdKeyValueIndex(n.get(), &key, &value, i); // copies by default (nrrdStateKeyValueReturnInternalPointers)
        if (key && value)
            vol->metadata.insert(QString::fromUtf8(key), QString::fromUtf8(value));
        free(key);
        free(value);
    }
    if (n->content)
        vol->metadata.insert(QStringLiteral("Description"), QString::fromUtf8(n->content));
    vol->markModified();
    if (options.progress)
        options.progress(1.0);
    return LoadResult::success(path, vol, warnings, lcNrrd());
}

} // namespace palpate
