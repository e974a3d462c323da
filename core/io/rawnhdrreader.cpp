// SPDX-License-Identifier: MIT
#include "core/io/rawnhdrreader.h"

#include "core/io/rawreader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

namespace palpate {

namespace {

constexpr qint64 kMaxHeaderBytes = 64 * 1024;

// "(x,y,z)" vectors of `space directions` / `space origin`; "none" gives nullopt.
std::optional<glm::dvec3> parseVector(const QString &text)
{
    static const QRegularExpression re(QStringLiteral("^\\(\\s*([^,()]+),([^,()]+),([^,()]+)\\)$"));
    const QRegularExpressionMatch m = re.match(text.trimmed());
    if (!m.hasMatch())
        return std::nullopt;
    glm::dvec3 v(0.0);
    for (int a = 0; a < 3; ++a) {
        bool ok = false;
        v[a] = m.captured(1 + a).trimmed().toDouble(&ok);
        if (!ok)
            return std::nullopt;
    }
    return v;
}

} // namespace

std::optional<RawNhdrHeader> parseRawNhdr(const QString &nhdrPath, QString *error)
{
    auto fail = [error](const QString &why) {
        *error = why;
        return std::nullopt;
    };
    QFile file(nhdrPath);
    if (!file.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("cannot open: %1").arg(file.errorString()));
    const QByteArray head = file.read(kMaxHeaderBytes);
    static const QRegularExpression magic(QStringLiteral("^NRRD000[1-5]$"));
    QList<QByteArray> lines = head.split('\n');
    if (lines.isEmpty() || !magic.match(QString::fromLatin1(lines.front()).trimmed()).hasMatch())
        return fail(QStringLiteral("not a NRRD header (no NRRD0001–NRRD0005 magic line)"));

    RawNhdrHeader h;
    QMap<QString, QString> fields;
    bool ended = false;
    for (qsizetype i = 1; i < lines.size(); ++i) {
        const QString line = QString::fromUtf8(lines[i]).trimmed();
        if (line.isEmpty()) {
            ended = true; // a blank line ends the header; detached data follows nothing here
            break;
        }
        if (line.startsWith(QLatin1Char('#')))
            continue;
        if (const qsizetype kv = line.indexOf(QStringLiteral(":=")); kv > 0) {
            h.keyValues.insert(line.left(kv), line.mid(kv + 2));
            continue;
        }
        const qsizetype colon = line.indexOf(QStringLiteral(": "));
        if (colon <= 0)
            return fail(QStringLiteral("header line %1 is not \"field: value\": %2").arg(i + 1).arg(line.left(80)));
        fields.insert(line.left(colon).trimmed().toLower(), line.mid(colon + 2).trimmed());
    }
    Q_UNUSED(ended); // a header without the final blank line is accepted: some published .nhdr files lack it

    auto need = [&](const char *key) { return fields.value(QLatin1String(key)); };
    if (!fields.contains(QStringLiteral("data file")) && !fields.contains(QStringLiteral("datafile")))
        return fail(QStringLiteral("NRRD with attached data: only detached raw headers (.nhdr) are read here"));
    const QString dataFile = fields.contains(QStringLiteral("data file")) ? need("data file") : need("datafile");
    if (dataFile.startsWith(u"LIST") || dataFile.contains(QLatin1Char(' ')))
        return fail(QStringLiteral("data file \"%1\": multi-file NRRD data is not supported").arg(dataFile));
    const QString encoding = need("encoding").toLower();
    if (encoding != u"raw")
        return fail(QStringLiteral("encoding \"%1\" is not raw").arg(encoding));
    if (need("dimension") != u"3")
        return fail(QStringLiteral("dimension \"%1\": only 3-D scalar volumes are supported").arg(need("dimension")));
    QString typeName = need("type").simplified().toLower();
    if (typeName.endsWith(u"short int"))
        typeName.chop(4); // NRRD's "unsigned short int" / "signed short int" spellings
    const std::optional<VoxelType> type = voxelTypeFromName(typeName);
    if (type) {
        h.layout.type = *type;
    } else if (typeName == u"double") {
        h.layout.type = VoxelType::Float32;
        h.layout.float64Source = true;
    } else {
        return fail(QStringLiteral("type \"%1\" is not supported").arg(need("type")));
    }
    const QStringList sizes = need("sizes").simplified().split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (sizes.size() != 3)
        return fail(QStringLiteral("sizes \"%1\" must give three numbers").arg(need("sizes")));
    for (int a = 0; a < 3; ++a) {
        bool ok = false;
        h.layout.dims[a] = sizes[a].toInt(&ok);
        if (!ok || h.layout.dims[a] <= 0)
            return fail(QStringLiteral("sizes \"%1\" must be positive integers").arg(need("sizes")));
    }
    const QString endian = need("endian").toLower();
    if (h.layout.sampleBytes() > 1 && endian != u"little" && endian != u"big")
        return fail(QStringLiteral("endian \"%1\" must be little or big").arg(endian));
    h.layout.bigEndian = endian == u"big";
    if (fields.contains(QStringLiteral("line skip")) && need("line skip") != u"0")
        return fail(QStringLiteral("line skip is not supported"));
    if (fields.contains(QStringLiteral("byte skip"))) {
        bool ok = false;
        h.layout.headerSkip = need("byte skip").toLongLong(&ok);
        if (!ok || h.layout.headerSkip < -1)
            return fail(QStringLiteral("byte skip \"%1\" must be -1 or a non-negative integer").arg(need("byte skip")));
    }

    const QString space = need("space").toLower();
    const bool ras = space == u"right-anterior-superior" || space == u"ras";
    if (!space.isEmpty() && !ras && space != u"left-posterior-superior" && space != u"lps")
        h.warnings << QStringLiteral("space \"%1\" is read as LPS").arg(space);
    if (fields.contains(QStringLiteral("space directions"))) {
        static const QRegularExpression vec(QStringLiteral("\\([^)]*\\)|none"));
        QList<glm::dvec3> axes;
        for (auto it = vec.globalMatch(need("space directions")); it.hasNext();) {
            const auto v = parseVector(it.next().captured(0));
            if (!v)
                return fail(
                    QStringLiteral("space directions \"%1\" must be three vectors").arg(need("space directions")));
            axes << *v;
        }
        if (axes.size() != 3)
            return fail(QStringLiteral("space directions \"%1\" must be three vectors").arg(need("space directions")));
        for (int a = 0; a < 3; ++a) {
            const double len = glm::length(axes[a]);
            if (!(len > 0.0))
                return fail(QStringLiteral("space direction %1 has zero length").arg(a));
            h.layout.spacing[a] = len;
            h.layout.direction[a] = axes[a] / len;
        }
    } else if (fields.contains(QStringLiteral("spacings"))) {
        const QStringList s = need("spacings").split(QLatin1Char(' '), Qt::SkipEmptyParts);
        for (int a = 0; a < 3 && a < s.size(); ++a) {
            bool ok = false;
            const double v = s[a].toDouble(&ok);
            if (ok && v > 0.0)
                h.layout.spacing[a] = v;
        }
    }
    if (fields.contains(QStringLiteral("space origin"))) {
        const auto o = parseVector(need("space origin"));
        if (!o)
            return fail(QStringLiteral("space origin \"%1\" is not a vector").arg(need("space origin")));
        h.layout.origin = *o;
    }
    if (ras) { // LPS = RAS with x and y negated
        h.layout.origin.x = -h.layout.origin.x;
        h.layout.origin.y = -h.layout.origin.y;
        for (int a = 0; a < 3; ++a) {
            h.layout.direction[a].x = -h.layout.direction[a].x;
            h.layout.direction[a].y = -h.layout.direction[a].y;
        }
    }
    h.dataPath = QFileInfo(dataFile).isAbsolute() ? dataFile : QFileInfo(nhdrPath).dir().filePath(dataFile);
    return h;
}

LoadResult readRawNhdr(const QString &nhdrPath, const LoadOptions &options)
{
    QString error;
    const std::optional<RawNhdrHeader> h = parseRawNhdr(nhdrPath, &error);
    if (!h)
        return LoadResult::failure(nhdrPath, error);
    LoadResult r = readRawVolume(h->dataPath, h->layout, options, nhdrPath);
    if (r.volume) {
        for (auto it = h->keyValues.cbegin(); it != h->keyValues.cend(); ++it) {
            if (!r.volume->metadata.contains(it.key()))
                r.volume->metadata.insert(it.key(), it.value());
        }
        r.volume->metadata.insert(QStringLiteral("format"), QStringLiteral("NRRD detached header + RAW"));
        if (!r.volume->metadata.contains(QStringLiteral("description")))
            r.volume->metadata.insert(QStringLiteral("description"), QFileInfo(nhdrPath).completeBaseName());
        r.warnings << h->warnings;
    }
    return r;
}

} // namespace palpate
