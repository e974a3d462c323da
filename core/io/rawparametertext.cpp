// SPDX-License-Identifier: MIT
#include "core/io/rawparametertext.h"

#include <QRegularExpression>

#include <cmath>

namespace palpate {

namespace {

QStringList splitTriple(const QString &text)
{
    static const QRegularExpression separators(QStringLiteral("[x×, ]+"), QRegularExpression::CaseInsensitiveOption);
    return text.trimmed().split(separators, Qt::SkipEmptyParts);
}

} // namespace

std::optional<glm::ivec3> parseRawDims(const QString &text)
{
    const QStringList parts = splitTriple(text);
    if (parts.size() != 3)
        return std::nullopt;
    glm::ivec3 d(0);
    for (int a = 0; a < 3; ++a) {
        bool ok = false;
        d[a] = parts[a].toInt(&ok);
        if (!ok || d[a] <= 0)
            return std::nullopt;
    }
    return d;
}

std::optional<glm::dvec3> parseRawSpacing(const QString &text)
{
    const QStringList parts = splitTriple(text);
    if (parts.size() != 1 && parts.size() != 3)
        return std::nullopt;
    glm::dvec3 s(0.0);
    for (int a = 0; a < 3; ++a) {
        bool ok = false;
        s[a] = parts[parts.size() == 1 ? 0 : a].toDouble(&ok);
        if (!ok || !(s[a] > 0.0) || !std::isfinite(s[a]))
            return std::nullopt;
    }
    return s;
}

std::optional<bool> parseRawBigEndian(const QString &text)
{
    const QString t = text.trimmed().toLower();
    if (t == u"little" || t == u"le" || t == u"little-endian")
        return false;
    if (t == u"big" || t == u"be" || t == u"big-endian")
        return true;
    return std::nullopt;
}

std::optional<std::int64_t> parseRawSkip(const QString &text)
{
    bool ok = false;
    const qlonglong v = text.trimmed().toLongLong(&ok);
    if (!ok || v < 0)
        return std::nullopt;
    return v;
}

bool setRawParameter(RawParameters &p, const QString &key, const QString &value, QString *error)
{
    auto bad = [&](const char *expected) {
        if (error)
            *error = QStringLiteral("--raw-%1 \"%2\": expected %3").arg(key, value, QLatin1String(expected));
        return false;
    };
    if (key == u"dims") {
        p.dims = parseRawDims(value);
        return p.dims ? true : bad("three positive integers, e.g. 256x256x225");
    }
    if (key == u"type") {
        p.type = voxelTypeFromName(value);
        return p.type ? true : bad("uint8, int8, uint16, int16, uint32, int32 or float32");
    }
    if (key == u"endian") {
        p.bigEndian = parseRawBigEndian(value);
        return p.bigEndian ? true : bad("little or big");
    }
    if (key == u"skip") {
        p.headerSkip = parseRawSkip(value);
        return p.headerSkip ? true : bad("a non-negative byte count");
    }
    if (key == u"spacing") {
        p.spacing = parseRawSpacing(value);
        return p.spacing ? true : bad("one or three positive numbers in mm, e.g. 0.7,0.7,1.25");
    }
    if (error)
        *error = QStringLiteral("unknown option --raw-%1").arg(key);
    return false;
}

} // namespace palpate
