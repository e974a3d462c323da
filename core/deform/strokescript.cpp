// SPDX-License-Identifier: MIT
#include "core/deform/strokescript.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>

namespace palpate {

namespace {

const char *toolName(ScriptedStroke::Tool t)
{
    switch (t) {
    case ScriptedStroke::Tool::Grab:
        return "grab";
    case ScriptedStroke::Tool::Push:
        return "push";
    case ScriptedStroke::Tool::Reset:
        return "reset";
    }
    return "grab";
}

std::optional<glm::dvec3> vec3Of(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3)
        return std::nullopt;
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!a[i].isDouble() || !std::isfinite(a[i].toDouble()))
            return std::nullopt;
        out[i] = a[i].toDouble();
    }
    return out;
}

QJsonArray arrayOf(const glm::dvec3 &v)
{
    return QJsonArray { v.x, v.y, v.z };
}

bool insideBox(const VolumeGeometry &g, const glm::dvec3 &lps)
{
    const glm::dvec3 b = DeformationGrid::boxMmFromLps(g, lps);
    const glm::dvec3 size = g.boxSizeMm();
    constexpr double tol = 1e-6;
    return glm::all(glm::greaterThanEqual(b, glm::dvec3(-tol))) && glm::all(glm::lessThanEqual(b, size + tol));
}

} // namespace

std::optional<std::vector<ScriptedStroke>> StrokeScript::parse(
    const QByteArray &json, const VolumeGeometry &volume, QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<std::vector<ScriptedStroke>> {
        if (error)
            *error = why;
        return std::nullopt;
    };
    QJsonParseError pe;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &pe);
    if (pe.error != QJsonParseError::NoError)
        return fail(QStringLiteral("not valid JSON at offset %1: %2").arg(pe.offset).arg(pe.errorString()));
    if (!doc.isObject() || !doc.object().value(QStringLiteral("strokes")).isArray())
        return fail(QStringLiteral("expected an object with a \"strokes\" array"));
    const QJsonArray list = doc.object().value(QStringLiteral("strokes")).toArray();
    std::vector<ScriptedStroke> out;
    for (int i = 0; i < list.size(); ++i) {
        const QJsonObject o = list[i].toObject();
        const QString tool = o.value(QStringLiteral("tool")).toString();
        auto bad = [&](const QString &why) {
            return fail(
                QStringLiteral("stroke %1 (%2): %3").arg(i + 1).arg(tool.isEmpty() ? QStringLiteral("?") : tool, why));
        };
        if (!list[i].isObject())
            return bad(QStringLiteral("not an object"));
        ScriptedStroke s;
        if (tool == QLatin1String("grab"))
            s.tool = ScriptedStroke::Tool::Grab;
        else if (tool == QLatin1String("push"))
            s.tool = ScriptedStroke::Tool::Push;
        else if (tool == QLatin1String("reset"))
            s.tool = ScriptedStroke::Tool::Reset;
        else
            return bad(QStringLiteral("unknown tool (expected grab, push or reset)"));
        if (s.tool != ScriptedStroke::Tool::Reset) {
            const char *ka = s.tool == ScriptedStroke::Tool::Grab ? "at" : "from";
            const char *kb = s.tool == ScriptedStroke::Tool::Grab ? "drag" : "to";
            const std::optional<glm::dvec3> a = vec3Of(o.value(QLatin1String(ka)));
            const std::optional<glm::dvec3> b = vec3Of(o.value(QLatin1String(kb)));
            if (!a || !b)
                return bad(QStringLiteral("\"%1\" and \"%2\" must each be three numbers")
                               .arg(QLatin1String(ka), QLatin1String(kb)));
            s.a = *a;
            s.b = *b;
            if (!insideBox(volume, s.a))
                return bad(QStringLiteral("\"%1\" (%2, %3, %4) lies outside the volume box")
                               .arg(QLatin1String(ka))
                               .arg(s.a.x)
                               .arg(s.a.y)
                               .arg(s.a.z));
            if (s.tool == ScriptedStroke::Tool::Push && !insideBox(volume, s.b))
                return bad(
                    QStringLiteral("\"to\" (%1, %2, %3) lies outside the volume box").arg(s.b.x).arg(s.b.y).arg(s.b.z));
            const QJsonValue r = o.value(QStringLiteral("radius"));
            if (!r.isDouble() || !(r.toDouble() > 0.0) || !std::isfinite(r.toDouble()))
                return bad(QStringLiteral("\"radius\" must be a positive number of mm"));
            s.radius = r.toDouble();
            s.influence = DeformationEngine::defaultInfluenceMm(s.radius);
            if (o.contains(QStringLiteral("influence"))) {
                const QJsonValue inf = o.value(QStringLiteral("influence"));
                if (!inf.isDouble() || !(inf.toDouble() > 0.0) || !std::isfinite(inf.toDouble()))
                    return bad(QStringLiteral("\"influence\" must be a positive number of mm"));
                s.influence = inf.toDouble();
            }
        }
        out.push_back(s);
    }
    return out;
}

QByteArray StrokeScript::write(const std::vector<ScriptedStroke> &strokes)
{
    QJsonArray list;
    for (const ScriptedStroke &s : strokes) {
        QJsonObject o { { QStringLiteral("tool"), QLatin1String(toolName(s.tool)) } };
        if (s.tool == ScriptedStroke::Tool::Grab) {
            o.insert(QStringLiteral("at"), arrayOf(s.a));
            o.insert(QStringLiteral("drag"), arrayOf(s.b));
        } else if (s.tool == ScriptedStroke::Tool::Push) {
            o.insert(QStringLiteral("from"), arrayOf(s.a));
            o.insert(QStringLiteral("to"), arrayOf(s.b));
        }
        if (s.tool != ScriptedStroke::Tool::Reset) {
            o.insert(QStringLiteral("radius"), s.radius);
            if (s.influence > 0.0)
                o.insert(QStringLiteral("influence"), s.influence);
        }
        list.append(o);
    }
    return QJsonDocument(QJsonObject { { QStringLiteral("strokes"), list } }).toJson(QJsonDocument::Indented);
}

std::vector<ScriptedStroke> StrokeScript::fromLog(const StrokeLog &log, const VolumeGeometry &volume)
{
    std::vector<ScriptedStroke> out;
    std::optional<ScriptedStroke> sweep;
    auto flush = [&] {
        if (sweep)
            out.push_back(*sweep);
        sweep.reset();
    };
    for (const Stroke &s : log.strokes()) {
        switch (s.kind) {
        case Stroke::Kind::Grab:
            flush();
            out.push_back({ ScriptedStroke::Tool::Grab, DeformationGrid::lpsFromBoxMm(volume, s.point),
                DeformationGrid::lpsVectorFromBox(volume, s.vector), s.radius, s.influence });
            break;
        case Stroke::Kind::Push: {
            const glm::dvec3 c = DeformationGrid::lpsFromBoxMm(volume, s.point);
            if (!sweep)
                sweep = ScriptedStroke { ScriptedStroke::Tool::Push, c, c, s.radius, s.influence };
            sweep->b = c;
            break;
        }
        case Stroke::Kind::Reset:
            flush();
            out.push_back({ ScriptedStroke::Tool::Reset, glm::dvec3(0.0), glm::dvec3(0.0), 0.0, 0.0 });
            break;
        case Stroke::Kind::Settle:
            flush();
            break;
        }
    }
    flush();
    return out;
}

} // namespace palpate
