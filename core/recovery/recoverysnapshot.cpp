// SPDX-License-Identifier: MIT
#include "core/recovery/recoverysnapshot.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>

namespace palpate {

namespace {

QJsonArray triple(double x, double y, double z)
{
    return QJsonArray { x, y, z };
}

std::optional<glm::dvec3> readTriple(const QJsonValue &v)
{
    const QJsonArray a = v.toArray();
    if (!v.isArray() || a.size() != 3)
        return std::nullopt;
    glm::dvec3 out;
    for (int i = 0; i < 3; ++i) {
        if (!a.at(i).isDouble() || !std::isfinite(a.at(i).toDouble()))
            return std::nullopt;
        out[i] = a.at(i).toDouble();
    }
    return out;
}

QJsonObject rawToJson(const RawParameters &p)
{
    QJsonObject o;
    if (p.dims)
        o.insert(QStringLiteral("dims"), triple(p.dims->x, p.dims->y, p.dims->z));
    if (p.type)
        o.insert(QStringLiteral("type"), voxelTypeName(*p.type));
    if (p.bigEndian)
        o.insert(QStringLiteral("bigEndian"), *p.bigEndian);
    if (p.headerSkip)
        o.insert(QStringLiteral("headerSkip"), QString::number(*p.headerSkip)); // a string: 64-bit exact
    if (p.spacing)
        o.insert(QStringLiteral("spacing"), triple(p.spacing->x, p.spacing->y, p.spacing->z));
    return o;
}

bool rawFromJson(const QJsonObject &o, RawParameters *p, QString *error)
{
    if (o.contains(QStringLiteral("dims"))) {
        const auto d = readTriple(o.value(QStringLiteral("dims")));
        if (!d || *d != glm::floor(*d) || glm::any(glm::lessThan(*d, glm::dvec3(1.0)))
            || glm::any(glm::greaterThan(*d, glm::dvec3(std::numeric_limits<int>::max())))) {
            *error = QStringLiteral("load.raw.dims must be three positive integers");
            return false;
        }
        p->dims = glm::ivec3(*d);
    }
    if (o.contains(QStringLiteral("type"))) {
        p->type = voxelTypeFromName(o.value(QStringLiteral("type")).toString());
        if (!p->type) {
            *error = QStringLiteral("load.raw.type is not a voxel type");
            return false;
        }
    }
    if (o.contains(QStringLiteral("bigEndian")))
        p->bigEndian = o.value(QStringLiteral("bigEndian")).toBool();
    if (o.contains(QStringLiteral("headerSkip"))) {
        bool ok = false;
        p->headerSkip = o.value(QStringLiteral("headerSkip")).toString().toLongLong(&ok);
        if (!ok) {
            *error = QStringLiteral("load.raw.headerSkip is not an integer");
            return false;
        }
    }
    if (o.contains(QStringLiteral("spacing"))) {
        p->spacing = readTriple(o.value(QStringLiteral("spacing")));
        if (!p->spacing) {
            *error = QStringLiteral("load.raw.spacing must be three numbers");
            return false;
        }
    }
    return true;
}

} // namespace

QByteArray RecoverySnapshot::toJson(const QString &stateFileName) const
{
    QJsonObject load;
    load.insert(QStringLiteral("raw"), rawToJson(loadOptions.raw));
    if (!loadOptions.seriesId.isEmpty())
        load.insert(QStringLiteral("seriesId"), loadOptions.seriesId);
    QJsonObject root;
    root.insert(QStringLiteral("format"), QLatin1String(kFormat));
    root.insert(QStringLiteral("version"), kVersion);
    root.insert(QStringLiteral("source"), source);
    root.insert(QStringLiteral("load"), load);
    root.insert(QStringLiteral("transferFunction"), QJsonDocument::fromJson(transferFunction.toJson()).object());
    root.insert(QStringLiteral("deformationState"), stateFileName);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<RecoverySnapshot> RecoverySnapshot::fromJson(
    const QByteArray &json, QString *stateFileName, QString *error)
{
    auto fail = [error](const QString &why) -> std::optional<RecoverySnapshot> {
        *error = why;
        return std::nullopt;
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError || !doc.isObject())
        return fail(QStringLiteral("not a JSON object (%1)").arg(parseError.errorString()));
    const QJsonObject root = doc.object();
    if (root.value(QStringLiteral("format")).toString() != QLatin1String(kFormat))
        return fail(QStringLiteral("not a Palpate recovery file"));
    if (root.value(QStringLiteral("version")).toInt() != kVersion)
        return fail(QStringLiteral("recovery file version %1 is not supported")
                        .arg(root.value(QStringLiteral("version")).toInt()));
    RecoverySnapshot s;
    s.source = root.value(QStringLiteral("source")).toString();
    if (s.source.isEmpty())
        return fail(QStringLiteral("the recovery file names no volume"));
    const QJsonObject load = root.value(QStringLiteral("load")).toObject();
    if (!rawFromJson(load.value(QStringLiteral("raw")).toObject(), &s.loadOptions.raw, error))
        return std::nullopt;
    s.loadOptions.seriesId = load.value(QStringLiteral("seriesId")).toString();
    QString why;
    const auto tf = TransferFunction::fromJson(
        QJsonDocument(root.value(QStringLiteral("transferFunction")).toObject()).toJson(), &why);
    if (!tf)
        return fail(QStringLiteral("transfer function: %1").arg(why));
    s.transferFunction = *tf;
    *stateFileName = root.value(QStringLiteral("deformationState")).toString();
    if (stateFileName->isEmpty() || stateFileName->contains(QLatin1Char('/')))
        return fail(QStringLiteral("the recovery file names no deformation state beside it"));
    return s;
}

} // namespace palpate
