// SPDX-License-Identifier: MIT
#include "core/io/rawwriter.h"
#include "core/io/savefilecommit.h"

#include <QDir>
#include <QFileInfo>
#include <QSaveFile>
#include <QtEndian>

#include <algorithm>
#include <vector>

namespace palpate {

namespace {

constexpr std::int64_t kChunkBytes = 8 << 20;

QString voreenFormat(VoxelType type)
{
    switch (type) {
    case VoxelType::UInt8:
        return QStringLiteral("UCHAR");
    case VoxelType::Int8:
        return QStringLiteral("CHAR");
    case VoxelType::UInt16:
        return QStringLiteral("USHORT");
    case VoxelType::Int16:
        return QStringLiteral("SHORT");
    case VoxelType::UInt32:
        return QStringLiteral("UINT");
    case VoxelType::Int32:
        return QStringLiteral("INT");
    case VoxelType::Float32:
        break;
    }
    return QStringLiteral("FLOAT");
}

QString nrrdType(VoxelType type)
{
    switch (type) {
    case VoxelType::UInt8:
        return QStringLiteral("uchar");
    case VoxelType::Int8:
        return QStringLiteral("signed char");
    case VoxelType::UInt16:
        return QStringLiteral("ushort");
    case VoxelType::Int16:
        return QStringLiteral("short");
    case VoxelType::UInt32:
        return QStringLiteral("uint");
    case VoxelType::Int32:
        return QStringLiteral("int");
    case VoxelType::Float32:
        break;
    }
    return QStringLiteral("float");
}

QString num(double v)
{
    return QString::number(v, 'g', 17);
}

QString vec(const glm::dvec3 &v)
{
    return QStringLiteral("(%1,%2,%3)").arg(num(v.x), num(v.y), num(v.z));
}

QString headerText(const Volume &volume, const QString &dataName, RawHeaderKind kind)
{
    const VolumeGeometry &g = volume.geometry();
    QString t;
    if (kind == RawHeaderKind::VoreenDat) {
        t += QStringLiteral("ObjectFileName: %1\n").arg(dataName);
        t += QStringLiteral("Resolution: %1 %2 %3\n").arg(g.dims.x).arg(g.dims.y).arg(g.dims.z);
        t += QStringLiteral("SliceThickness: %1 %2 %3\n").arg(num(g.spacing.x), num(g.spacing.y), num(g.spacing.z));
        t += QStringLiteral("Format: %1\n").arg(voreenFormat(volume.voxelType()));
        t += QStringLiteral("ObjectModel: I\nByteOrder: little-endian\n");
        if (const QString m = volume.metadata.value(QStringLiteral("modality")); !m.isEmpty())
            t += QStringLiteral("Modality: %1\n").arg(m);
        return t;
    }
    t += QStringLiteral("NRRD0004\n# written by Palpate %1\n").arg(QStringLiteral(PALPATE_VERSION));
    t += QStringLiteral("type: %1\ndimension: 3\nspace: left-posterior-superior\n").arg(nrrdType(volume.voxelType()));
    t += QStringLiteral("sizes: %1 %2 %3\n").arg(g.dims.x).arg(g.dims.y).arg(g.dims.z);
    t += QStringLiteral("space directions: %1 %2 %3\n")
             .arg(vec(g.direction[0] * g.spacing.x), vec(g.direction[1] * g.spacing.y),
                 vec(g.direction[2] * g.spacing.z));
    t += QStringLiteral("kinds: domain domain domain\nendian: little\nencoding: raw\n");
    t += QStringLiteral("space origin: %1\n").arg(vec(g.origin));
    // The keys that describe the file a volume was read from would be wrong for the file written here.
    static const QStringList sourceKeys { QStringLiteral("dataFile"), QStringLiteral("format"),
        QStringLiteral("byteOrder"), QStringLiteral("headerSkip") };
    for (auto it = volume.metadata.cbegin(); it != volume.metadata.cend(); ++it) {
        // key:=value may not hold a newline or ":=" in the key
        if (!sourceKeys.contains(it.key()) && !it.key().contains(QStringLiteral(":="))
            && !it.key().contains(QLatin1Char('\n')) && !it.value().contains(QLatin1Char('\n')))
            t += QStringLiteral("%1:=%2\n").arg(it.key(), it.value());
    }
    t += QStringLiteral("data file: %1\n").arg(dataName);
    return t;
}

} // namespace

WriteResult writeRawVolume(const Volume &volume, const QString &rawPath, RawHeaderKind kind)
{
    const QFileInfo info(rawPath);
    const QString headerPath = info.dir().filePath(
        info.completeBaseName() + (kind == RawHeaderKind::Nhdr ? QStringLiteral(".nhdr") : QStringLiteral(".dat")));
    WriteResult result;
    result.dataPath = rawPath;
    result.headerPath = headerPath;
    result.path = headerPath;
    auto fail = [&](const QString &path, const QString &why) {
        result.path = path;
        result.error = why;
        return result;
    };
    if (headerPath == rawPath)
        return fail(rawPath, QStringLiteral("the data file needs a name different from its header's"));

    QSaveFile data(rawPath);
    if (!data.open(QIODevice::WriteOnly))
        return fail(rawPath, QStringLiteral("cannot write: %1").arg(data.errorString()));
    const auto *bytes = static_cast<const char *>(volume.data());
    const std::int64_t total = volume.byteSize();
    const std::size_t sample = voxelTypeSize(volume.voxelType());
    const std::int64_t chunk = kChunkBytes - kChunkBytes % std::int64_t(sample);
    std::vector<char> swapped;
    for (std::int64_t done = 0; done < total;) {
        const std::int64_t n = std::min(chunk, total - done);
        const char *src = bytes + done;
        if (QSysInfo::ByteOrder == QSysInfo::BigEndian && sample > 1) {
            swapped.resize(std::size_t(n));
            const auto count = qsizetype(n / std::int64_t(sample));
            if (sample == 2)
                qToLittleEndian<quint16>(src, count, swapped.data());
            else
                qToLittleEndian<quint32>(src, count, swapped.data());
            src = swapped.data();
        }
        if (data.write(src, n) != n)
            return fail(rawPath, QStringLiteral("write failed: %1").arg(data.errorString()));
        done += n;
    }

    QSaveFile header(headerPath);
    if (!header.open(QIODevice::WriteOnly | QIODevice::Text))
        return fail(headerPath, QStringLiteral("cannot write: %1").arg(header.errorString()));
    const QByteArray text = headerText(volume, info.fileName(), kind).toUtf8();
    if (header.write(text) != text.size())
        return fail(headerPath, QStringLiteral("write failed: %1").arg(header.errorString()));
    // Commit the data first: a header never points at a file that is not there.
    if (!commitSaveFile(data))
        return fail(rawPath, QStringLiteral("cannot commit: %1").arg(data.errorString()));
    if (!commitSaveFile(header))
        return fail(headerPath, QStringLiteral("cannot commit: %1").arg(header.errorString()));
    return result;
}

} // namespace palpate
