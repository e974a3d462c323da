// SPDX-License-Identifier: MIT
#include "core/io/voreendatreader.h"

#include "core/io/rawreader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace palpate {

namespace {

constexpr qint64 kMaxHeaderBytes = 64 * 1024; // a .dat header is a dozen lines; anything larger is not one

struct VoreenFormat
{
    const char *name;
    VoxelType type;
    bool float64;
};

// Voreen's Format names for scalar volumes; USHORT_12 is 12-bit data stored in 16 bits.
constexpr VoreenFormat kFormats[] = {
    { "UCHAR", VoxelType::UInt8, false },
    { "CHAR", VoxelType::Int8, false },
    { "USHORT", VoxelType::UInt16, false },
    { "USHORT_12", VoxelType::UInt16, false },
    { "SHORT", VoxelType::Int16, false },
    { "UINT", VoxelType::UInt32, false },
    { "INT", VoxelType::Int32, false },
    { "FLOAT", VoxelType::Float32, false },
    { "DOUBLE", VoxelType::Float32, true },
};

std::optional<glm::dvec3> parseTriple(const QString &text, bool integers)
{
    const QStringList parts = text.simplified().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (parts.size() != 3)
        return std::nullopt;
    glm::dvec3 v(0.0);
    for (int a = 0; a < 3; ++a) {
        bool ok = false;
        if (integers) {
            v[a] = parts[a].toInt(&ok);
        } else {
            v[a] = parts[a].toDouble(&ok);
        }
        if (!ok)
            return std::nullopt;
    }
    return v;
}

} // namespace

bool looksLikeVoreenDatText(const QByteArray &head)
{
    for (const char c : head) {
        const auto u = static_cast<unsigned char>(c);
        if (u < 0x09 || (u > 0x0d && u < 0x20))
            return false; // binary
    }
    return head.contains("ObjectFileName") || head.contains("Resolution");
}

std::optional<VoreenDatHeader> parseVoreenDat(const QString &datPath, QString *error)
{
    auto fail = [error](const QString &why) {
        *error = why;
        return std::nullopt;
    };
    QFile file(datPath);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return fail(QStringLiteral("cannot open: %1").arg(file.errorString()));
    if (file.size() > kMaxHeaderBytes)
        return fail(QStringLiteral("%1 bytes is too large for a Voreen .dat text header").arg(file.size()));
    const QByteArray text = file.readAll();
    if (!looksLikeVoreenDatText(text))
        return fail(QStringLiteral("not a Voreen .dat text header (no ObjectFileName or Resolution line)"));

    VoreenDatHeader h;
    QString objectFile;
    std::optional<glm::dvec3> resolution;
    std::optional<VoreenFormat> format;
    int lineNo = 0;
    for (const QByteArray &raw : text.split('\n')) {
        ++lineNo;
        const QString line = QString::fromUtf8(raw).trimmed();
        if (line.isEmpty() || line.startsWith(QLatin1Char('#')))
            continue;
        const qsizetype colon = line.indexOf(QLatin1Char(':'));
        if (colon <= 0)
            return fail(QStringLiteral("line %1 is not \"Key: value\": %2").arg(lineNo).arg(line.left(80)));
        const QString key = line.left(colon).trimmed();
        const QString value = line.mid(colon + 1).trimmed();
        if (key == u"ObjectFileName") {
            objectFile = value;
        } else if (key == u"Resolution") {
            resolution = parseTriple(value, true);
            if (!resolution)
                return fail(
                    QStringLiteral("line %1: Resolution needs three integers, got \"%2\"").arg(lineNo).arg(value));
        } else if (key == u"SliceThickness") {
            const auto s = parseTriple(value, false);
            if (!s)
                return fail(
                    QStringLiteral("line %1: SliceThickness needs three numbers, got \"%2\"").arg(lineNo).arg(value));
            h.layout.spacing = *s;
        } else if (key == u"Format") {
            for (const VoreenFormat &f : kFormats) {
                if (value.compare(QLatin1String(f.name), Qt::CaseInsensitive) == 0)
                    format = f;
            }
            if (!format)
                return fail(QStringLiteral("line %1: unsupported Format \"%2\"").arg(lineNo).arg(value));
        } else if (key == u"ByteOrder") {
            if (value.compare(u"big-endian", Qt::CaseInsensitive) == 0)
                h.layout.bigEndian = true;
            else if (value.compare(u"little-endian", Qt::CaseInsensitive) != 0)
                return fail(QStringLiteral("line %1: ByteOrder must be little-endian or big-endian, got \"%2\"")
                                .arg(lineNo)
                                .arg(value));
        } else if (key == u"ObjectModel") {
            if (value.compare(u"I", Qt::CaseInsensitive) != 0)
                return fail(QStringLiteral("ObjectModel %1 is not a scalar volume (only I is supported)").arg(value));
        } else if (key == u"TransformMatrix") {
            h.warnings << QStringLiteral("the .dat TransformMatrix is ignored; the volume sits at the origin");
        } else {
            h.metadata.insert(key, value);
        }
    }
    if (objectFile.isEmpty())
        return fail(QStringLiteral("no ObjectFileName line"));
    if (!resolution)
        return fail(QStringLiteral("no Resolution line"));
    if (!format)
        return fail(QStringLiteral("no Format line"));
    h.layout.dims = glm::ivec3(*resolution);
    h.layout.type = format->type;
    h.layout.float64Source = format->float64;
    h.dataPath = QFileInfo(objectFile).isAbsolute() ? objectFile : QFileInfo(datPath).dir().filePath(objectFile);
    h.warnings.removeDuplicates();
    return h;
}

LoadResult readVoreenDat(const QString &datPath, const LoadOptions &options)
{
    QString error;
    const std::optional<VoreenDatHeader> h = parseVoreenDat(datPath, &error);
    if (!h)
        return LoadResult::failure(datPath, error);
    LoadResult r = readRawVolume(h->dataPath, h->layout, options, datPath);
    if (r.volume) {
        for (auto it = h->metadata.cbegin(); it != h->metadata.cend(); ++it)
            r.volume->metadata.insert(it.key() == u"Modality" ? QStringLiteral("modality") : it.key(), it.value());
        r.volume->metadata.insert(QStringLiteral("format"), QStringLiteral("Voreen .dat + RAW"));
        r.volume->metadata.insert(QStringLiteral("description"), QFileInfo(datPath).completeBaseName());
        r.warnings << h->warnings;
    }
    return r;
}

} // namespace palpate
