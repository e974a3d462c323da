// SPDX-License-Identifier: MIT
#include "core/deform/strokelog.h"

#include <QStringList>

#include <cmath>

namespace palpate {

namespace {
QString num(double v)
{
    return QString::number(v, 'g', 17);
}

const char *kindName(Stroke::Kind k)
{
    switch (k) {
    case Stroke::Kind::Grab:
        return "grab";
    case Stroke::Kind::Push:
        return "push";
    case Stroke::Kind::Reset:
        return "reset";
    case Stroke::Kind::Settle:
        return "settle";
    }
    return "grab";
}
} // namespace

QString Stroke::toText() const
{
    QStringList parts { QString::fromLatin1(kindName(kind)) };
    for (double v : { point.x, point.y, point.z, vector.x, vector.y, vector.z, radius })
        parts << num(v);
    if (influence > 0.0)
        parts << num(influence);
    return parts.join(QLatin1Char(' '));
}

std::optional<Stroke> Stroke::fromText(const QString &text)
{
    const QStringList parts = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (parts.size() != 8 && parts.size() != 9) // 9: with the influence distance (older logs have none)
        return std::nullopt;
    Stroke s;
    if (parts[0] == QLatin1String("grab"))
        s.kind = Kind::Grab;
    else if (parts[0] == QLatin1String("push"))
        s.kind = Kind::Push;
    else if (parts[0] == QLatin1String("reset"))
        s.kind = Kind::Reset;
    else if (parts[0] == QLatin1String("settle"))
        s.kind = Kind::Settle;
    else
        return std::nullopt;
    double v[8] = {};
    for (int i = 0; i + 1 < int(parts.size()); ++i) {
        bool ok = false;
        v[i] = parts[i + 1].toDouble(&ok);
        if (!ok || !std::isfinite(v[i]))
            return std::nullopt;
    }
    s.point = glm::dvec3(v[0], v[1], v[2]);
    s.vector = glm::dvec3(v[3], v[4], v[5]);
    s.radius = v[6];
    s.influence = v[7];
    if (!(s.influence >= 0.0))
        return std::nullopt;
    return s;
}

int StrokeLog::userStrokeCount() const
{
    int settles = 0, resets = 0;
    for (const Stroke &s : m_strokes) {
        settles += s.kind == Stroke::Kind::Settle ? 1 : 0;
        resets += s.kind == Stroke::Kind::Reset ? 1 : 0;
    }
    return settles > 0 ? settles + resets : size();
}

bool StrokeLog::removeLast(const Stroke &s)
{
    if (m_strokes.empty() || !(m_strokes.back() == s))
        return false;
    m_strokes.pop_back();
    return true;
}

QString StrokeLog::toText() const
{
    QStringList parts;
    for (const Stroke &s : m_strokes)
        parts << s.toText();
    return parts.join(QLatin1Char(';'));
}

std::optional<StrokeLog> StrokeLog::fromText(const QString &text)
{
    StrokeLog log;
    for (const QString &part : text.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        std::optional<Stroke> s = Stroke::fromText(part);
        if (!s)
            return std::nullopt;
        log.append(*s);
    }
    return log;
}

} // namespace palpate
