// SPDX-License-Identifier: MIT
#include "core/io/rawreader.h"

#include "core/io/iologging.h"

#include <QFile>
#include <QFileInfo>
#include <QtEndian>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace palpate {

namespace {

constexpr std::int64_t kChunkBytes = 8 << 20; // small enough for responsive progress, large enough for throughput

// Converts `count` samples of `bytes` each at `p` from the file's byte order to the host's, in place.
void toHostOrder(void *p, std::size_t bytes, std::int64_t count, bool bigEndian)
{
    if (bytes == 1)
        return;
    const auto n = qsizetype(count);
    if (bigEndian) {
        switch (bytes) {
        case 2:
            qFromBigEndian<quint16>(p, n, p);
            break;
        case 4:
            qFromBigEndian<quint32>(p, n, p);
            break;
        case 8:
            qFromBigEndian<quint64>(p, n, p);
            break;
        default:
            Q_ASSERT(false);
        }
    } else {
        switch (bytes) {
        case 2:
            qFromLittleEndian<quint16>(p, n, p);
            break;
        case 4:
            qFromLittleEndian<quint32>(p, n, p);
            break;
        case 8:
            qFromLittleEndian<quint64>(p, n, p);
            break;
        default:
            Q_ASSERT(false);
        }
    }
}

QString mib(std::int64_t bytes)
{
    return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 1);
}

} // namespace

std::optional<RawLayout> rawLayoutFromParameters(const RawParameters &p)
{
    if (!p.complete())
        return std::nullopt;
    RawLayout layout;
    layout.dims = *p.dims;
    layout.type = *p.type;
    layout.bigEndian = p.bigEndian.value_or(false);
    layout.headerSkip = p.headerSkip.value_or(0);
    layout.spacing = p.spacing.value_or(glm::dvec3(1.0));
    return layout;
}

LoadResult readRawVolume(
    const QString &dataPath, const RawLayout &layout, const LoadOptions &options, const QString &reportPath)
{
    const QString path = reportPath.isEmpty() ? dataPath : reportPath;
    const QString dataNote
        = reportPath.isEmpty() || reportPath == dataPath ? QString() : QStringLiteral(" (data file %1)").arg(dataPath);
    auto fail = [&](const QString &why) { return LoadResult::failure(path, why + dataNote); };

    Q_ASSERT(!layout.float64Source || layout.type == VoxelType::Float32);
    const glm::ivec3 d = layout.dims;
    if (d.x <= 0 || d.y <= 0 || d.z <= 0)
        return fail(QStringLiteral("dimensions %1×%2×%3 must all be positive").arg(d.x).arg(d.y).arg(d.z));
    const std::int64_t bytes = layout.dataBytes();
    if (bytes < 0)
        return fail(QStringLiteral("dimensions %1×%2×%3 overflow a 64-bit byte count").arg(d.x).arg(d.y).arg(d.z));
    for (int a = 0; a < 3; ++a) {
        if (!(layout.spacing[a] > 0.0) || !std::isfinite(layout.spacing[a]))
            return fail(QStringLiteral("spacing %1 %2 %3 must be positive")
                            .arg(layout.spacing.x)
                            .arg(layout.spacing.y)
                            .arg(layout.spacing.z));
    }

    const QFileInfo info(dataPath);
    if (!info.exists())
        return fail(QStringLiteral("data file does not exist"));
    if (info.isDir())
        return fail(QStringLiteral("data path is a folder, not a file"));
    const std::int64_t fileSize = info.size();
    std::int64_t skip = layout.headerSkip;
    if (skip == -1)
        skip = fileSize - bytes; // NRRD "byte skip: -1": the voxels are the last bytes of the file
    if (skip < 0 && layout.headerSkip == -1)
        return fail(QStringLiteral("file is %1 bytes, smaller than the %2 bytes of voxel data (%3×%4×%5 %6)")
                        .arg(fileSize)
                        .arg(bytes)
                        .arg(d.x)
                        .arg(d.y)
                        .arg(d.z)
                        .arg(voxelTypeName(layout.type)));
    if (skip < 0)
        return fail(QStringLiteral("header skip %1 is negative").arg(skip));
    if (skip > fileSize)
        return fail(QStringLiteral("header of %1 bytes is larger than the file (%2 bytes)").arg(skip).arg(fileSize));
    if (fileSize - skip != bytes) {
        const std::int64_t expected = skip > std::numeric_limits<std::int64_t>::max() - bytes ? -1 : skip + bytes;
        return fail(QStringLiteral("file size does not match: expected %1 bytes (%2-byte header + %3×%4×%5 %6%7), "
                                   "actual %8 bytes")
                        .arg(expected)
                        .arg(skip)
                        .arg(d.x)
                        .arg(d.y)
                        .arg(d.z)
                        .arg(layout.float64Source ? QStringLiteral("float64") : voxelTypeName(layout.type))
                        .arg(layout.float64Source ? QStringLiteral(" read as float32") : QString())
                        .arg(fileSize));
    }

    QFile file(dataPath);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot open: %1").arg(file.errorString()));
    if (!file.seek(skip))
        return fail(QStringLiteral("cannot seek past the %1-byte header: %2").arg(skip).arg(file.errorString()));

    VolumeGeometry geometry;
    geometry.dims = d;
    geometry.spacing = layout.spacing;
    geometry.origin = layout.origin;
    geometry.direction = layout.direction;
    QString error;
    VolumePtr volume = Volume::create(geometry, layout.type, &error);
    if (!volume)
        return fail(error);

    const std::size_t sample = layout.sampleBytes();
    const std::int64_t chunk = kChunkBytes - kChunkBytes % std::int64_t(sample);
    // float64 is narrowed through one chunk-sized buffer; every other type lands in the volume directly.
    std::vector<double> staging(layout.float64Source ? std::size_t(chunk / 8) : 0);
    auto *out = static_cast<std::byte *>(volume->data());
    std::int64_t done = 0;
    while (done < bytes) {
        const std::int64_t want = std::min(chunk, bytes - done);
        void *dst = layout.float64Source ? static_cast<void *>(staging.data()) : static_cast<void *>(out + done);
        const qint64 got = file.read(static_cast<char *>(dst), want);
        if (got != want)
            return fail(QStringLiteral("read failed at byte %1 of %2: %3")
                            .arg(skip + done)
                            .arg(fileSize)
                            .arg(got < 0 ? file.errorString() : QStringLiteral("file ended early")));
        toHostOrder(dst, sample, want / std::int64_t(sample), layout.bigEndian);
        if (layout.float64Source) {
            auto *f = reinterpret_cast<float *>(out) + done / 8;
            for (std::int64_t i = 0; i < want / 8; ++i)
                f[i] = float(staging[std::size_t(i)]);
        }
        done += want;
        if (options.progress && !options.progress(double(done) / double(bytes))) {
            LoadResult r = LoadResult::failure(path, QStringLiteral("loading cancelled"));
            r.cancelled = true;
            return r;
        }
    }

    volume->metadata.insert(QStringLiteral("dataFile"), info.absoluteFilePath());
    if (!volume->metadata.contains(QStringLiteral("format")))
        volume->metadata.insert(QStringLiteral("format"), QStringLiteral("RAW"));
    volume->metadata.insert(
        QStringLiteral("byteOrder"), layout.bigEndian ? QStringLiteral("big-endian") : QStringLiteral("little-endian"));
    if (skip > 0)
        volume->metadata.insert(QStringLiteral("headerSkip"), QString::number(skip));
    qCDebug(lcIo) << "read" << dataPath << d.x << d.y << d.z << voxelTypeName(layout.type) << mib(bytes) << "MiB";
    LoadResult r;
    r.path = path;
    r.volume = std::move(volume);
    if (layout.float64Source)
        r.warnings << QStringLiteral("float64 samples were narrowed to float32");
    return r;
}

} // namespace palpate
