// SPDX-License-Identifier: MIT
#include "core/io/denreader.h"

#include "core/io/rawreader.h"

#include <QFile>
#include <QFileInfo>
#include <QtEndian>

#include <array>

namespace palpate {

namespace {

constexpr qint64 kLevoyHeaderBytes = 62;
constexpr qint64 kSixByteHeaderBytes = 6;

qint16 s16(const uchar *p, bool bigEndian)
{
    return bigEndian ? qFromBigEndian<qint16>(p) : qFromLittleEndian<qint16>(p);
}

std::optional<DenHeader> probeLevoy(const QByteArray &head, qint64 fileSize, QString *why)
{
    if (head.size() < 2)
        return std::nullopt;
    const auto *p = reinterpret_cast<const uchar *>(head.constData());
    bool bigEndian = false;
    if (p[0] == 1 && p[1] == 0)
        bigEndian = false; // MAP_CUR_VERSION in little-endian
    else if (p[0] == 0 && p[1] == 1)
        bigEndian = true; // read natively as 0x0100 on a little-endian host: MAP_CUR_VERSION_SWAB
    else {
        *why = QStringLiteral("no Levoy header (the first 16-bit value is 0x%1, not 1 or 0x0100)")
                   .arg(qFromLittleEndian<quint16>(p), 4, 16, QLatin1Char('0'));
        return std::nullopt;
    }
    const QString order = bigEndian ? QStringLiteral("big-endian") : QStringLiteral("little-endian");
    if (fileSize < kLevoyHeaderBytes) {
        *why = QStringLiteral("a %1 Levoy magic, but the file (%2 bytes) is shorter than the 62-byte header")
                   .arg(order)
                   .arg(fileSize);
        return std::nullopt;
    }
    const std::array<int, 3> len { s16(p + 50, bigEndian), s16(p + 52, bigEndian), s16(p + 54, bigEndian) };
    const qint32 mapLength = bigEndian ? qFromBigEndian<qint32>(p + 58) : qFromLittleEndian<qint32>(p + 58);
    if (len[0] <= 0 || len[1] <= 0 || len[2] <= 0) {
        *why = QStringLiteral("%1 Levoy header with map_len %2 %3 %4: every dimension must be positive")
                   .arg(order)
                   .arg(len[0])
                   .arg(len[1])
                   .arg(len[2]);
        return std::nullopt;
    }
    const std::int64_t product = std::int64_t(len[0]) * len[1] * len[2]; // ≤ 32767³, fits
    if (mapLength != product) {
        *why = QStringLiteral("%1 Levoy header is inconsistent: map_length %2 ≠ %3×%4×%5 = %6")
                   .arg(order)
                   .arg(mapLength)
                   .arg(len[0])
                   .arg(len[1])
                   .arg(len[2])
                   .arg(product);
        return std::nullopt;
    }
    if (fileSize != kLevoyHeaderBytes + product) {
        *why = QStringLiteral("%1 Levoy header %2×%3×%4 expects %5 bytes, the file has %6")
                   .arg(order)
                   .arg(len[0])
                   .arg(len[1])
                   .arg(len[2])
                   .arg(kLevoyHeaderBytes + product)
                   .arg(fileSize);
        return std::nullopt;
    }
    DenHeader h;
    h.variant = DenVariant::Levoy;
    h.formatName = QStringLiteral("DEN (Levoy/VolPack, %1 header)").arg(order);
    h.layout.dims = glm::ivec3(len[0], len[1], len[2]);
    h.layout.type = VoxelType::UInt8; // one byte per voxel: the byte order matters only for the header
    h.layout.headerSkip = kLevoyHeaderBytes;
    return h;
}

std::optional<DenHeader> probeSixByte(const QString &path, const QByteArray &head, qint64 fileSize, QString *why)
{
    if (fileSize < kSixByteHeaderBytes || head.size() < kSixByteHeaderBytes) {
        *why = QStringLiteral("too short (%1 bytes) for a 6-byte header").arg(fileSize);
        return std::nullopt;
    }
    const auto *p = reinterpret_cast<const uchar *>(head.constData());
    const std::array<int, 3> v { qFromLittleEndian<quint16>(p), qFromLittleEndian<quint16>(p + 2),
        qFromLittleEndian<quint16>(p + 4) };
    const std::int64_t n = std::int64_t(v[0]) * v[1] * v[2];
    const std::int64_t payload = fileSize - kSixByteHeaderBytes;
    std::int64_t element = 0;
    if (n > 0 && payload % n == 0)
        element = payload / n;
    const bool voreen = QFileInfo(path).suffix().compare(u"dat", Qt::CaseInsensitive) == 0;
    const bool fits = voreen ? element == 2 : (element == 1 || element == 2 || element == 4 || element == 8);
    if (!fits) {
        *why = QStringLiteral("no 6-byte header (%1×%2×%3 with %4 bytes per voxel does not make %5 bytes)")
                   .arg(v[0])
                   .arg(v[1])
                   .arg(v[2])
                   .arg(voreen ? QStringLiteral("2") : QStringLiteral("1, 2, 4 or 8"))
                   .arg(fileSize);
        return std::nullopt;
    }
    DenHeader h;
    h.layout.headerSkip = kSixByteHeaderBytes;
    if (voreen) {
        h.variant = DenVariant::Voreen6;
        h.formatName = QStringLiteral("Voreen binary .dat (6-byte header)");
        h.layout.dims = glm::ivec3(v[0], v[1], v[2]);
    } else {
        h.variant = DenVariant::Kct6;
        h.formatName = QStringLiteral("DEN (KCT 6-byte header)");
        h.layout.dims = glm::ivec3(v[1], v[0], v[2]); // KCT stores dimy first
        if (v[0] != v[1])
            h.warnings << QStringLiteral("6-byte header read in KCT order (y, x, z); a Voreen file stores x, y, z");
    }
    switch (element) {
    case 1:
        h.layout.type = VoxelType::UInt8;
        break;
    case 2:
        h.layout.type = VoxelType::UInt16;
        break;
    case 4:
        h.layout.type = VoxelType::Float32;
        break;
    default:
        h.layout.type = VoxelType::Float32;
        h.layout.float64Source = true;
        break;
    }
    return h;
}

} // namespace

std::optional<DenHeader> probeDenHeader(const QString &path, QString *whyNot)
{
    QString levoyWhy;
    QString sixWhy;
    auto fail = [&](const QString &why) {
        if (whyNot)
            *whyNot = why;
        return std::nullopt;
    };
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot open: %1").arg(file.errorString()));
    const qint64 size = file.size();
    const QByteArray head = file.read(kLevoyHeaderBytes);
    if (auto h = probeLevoy(head, size, &levoyWhy))
        return h;
    if (auto h = probeSixByte(path, head, size, &sixWhy))
        return h;
    return fail(QStringLiteral("not a DEN file: %1; %2").arg(levoyWhy, sixWhy));
}

LoadResult readDen(const QString &path, const LoadOptions &options)
{
    QString why;
    const std::optional<DenHeader> header = probeDenHeader(path, &why);
    if (!header)
        return LoadResult::failure(path, why);
    LoadResult r = readRawVolume(path, header->layout, options);
    if (r.volume) {
        r.volume->metadata.insert(QStringLiteral("format"), header->formatName);
        r.volume->metadata.insert(QStringLiteral("description"), QFileInfo(path).completeBaseName());
        r.warnings << header->warnings;
        if (header->variant == DenVariant::Levoy)
            r.warnings << QStringLiteral("DEN headers hold no spacing; using 1 mm");
    }
    return r;
}

} // namespace palpate
