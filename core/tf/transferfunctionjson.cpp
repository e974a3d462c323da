// SPDX-License-Identifier: MIT
// JSON and file forms of TransferFunction, kept apart from the sampling code.
#include "core/io/savefilecommit.h"
#include "core/tf/tflogging.h"
#include "core/tf/transferfunction.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>

#include <cmath>

namespace palpate {

Q_LOGGING_CATEGORY(lcTransferFunction, "palpate.tf")

namespace {

constexpr auto kFormat = "palpate-transfer-function";
// A TF file is a few kB; anything far bigger is not one, and we do not read it into memory.
constexpr qint64 kMaxFileBytes = 16 * 1024 * 1024;

void setError(QString *error, const QString &message)
{
    if (error)
        *error = message;
}

// Reads a finite number from obj[key], optionally limited to [lo, hi]; the message names where it failed.
bool readNumber(
    const QJsonObject &obj, const char *key, const QString &where, double lo, double hi, double *out, QString *error)
{
    const QJsonValue v = obj.value(QLatin1String(key));
    if (!v.isDouble()) {
        setError(error, QStringLiteral("%1.%2: expected a number").arg(where, QLatin1String(key)));
        return false;
    }
    const double d = v.toDouble();
    if (!std::isfinite(d) || d < lo || d > hi) {
        setError(error,
            QStringLiteral("%1.%2: %3 is outside [%4, %5]").arg(where, QLatin1String(key)).arg(d).arg(lo).arg(hi));
        return false;
    }
    *out = d;
    return true;
}

bool readPoint(const QJsonValue &v, const QString &where, TfPoint *p, QString *error)
{
    if (!v.isObject()) {
        setError(error, QStringLiteral("%1: expected an object").arg(where));
        return false;
    }
    const QJsonObject o = v.toObject();
    constexpr double big = 1e300; // any finite value is a valid data value
    if (!readNumber(o, "value", where, -big, big, &p->value, error)
        || !readNumber(o, "opacity", where, 0.0, 1.0, &p->opacity, error))
        return false;
    const QJsonValue c = o.value(QLatin1String("color"));
    const QJsonArray rgb = c.toArray();
    if (!c.isArray() || rgb.size() != 3) {
        setError(error, QStringLiteral("%1.color: expected an array of three numbers [r, g, b] in [0, 1]").arg(where));
        return false;
    }
    for (int i = 0; i < 3; ++i) {
        const double d = rgb.at(i).toDouble(-1.0);
        if (!rgb.at(i).isDouble() || !(d >= 0.0 && d <= 1.0)) {
            setError(error, QStringLiteral("%1.color[%2]: expected a number in [0, 1]").arg(where).arg(i));
            return false;
        }
        p->color[i] = float(d);
    }
    return true;
}

} // namespace

std::optional<TransferFunction> TransferFunction::fromJson(const QByteArray &json, QString *error)
{
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError) {
        setError(error,
            QStringLiteral("not valid JSON: %1 at offset %2").arg(parseError.errorString()).arg(parseError.offset));
        return std::nullopt;
    }
    if (!doc.isObject()) {
        setError(error, QStringLiteral("expected a JSON object at the top level"));
        return std::nullopt;
    }
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("format")).toString() != QLatin1String(kFormat)) {
        setError(error,
            QStringLiteral("not a Palpate transfer function (\"format\" must be \"%1\")").arg(QLatin1String(kFormat)));
        return std::nullopt;
    }
    const QJsonValue version = root.value(QLatin1String("version"));
    if (!version.isDouble() || version.toDouble() != std::floor(version.toDouble()) || version.toInt() < 1) {
        setError(error, QStringLiteral("\"version\" must be a positive integer"));
        return std::nullopt;
    }
    if (version.toInt() > kJsonVersion) {
        setError(error,
            QStringLiteral("version %1 is newer than this build reads (%2)").arg(version.toInt()).arg(kJsonVersion));
        return std::nullopt;
    }

    const QJsonValue pointsValue = root.value(QLatin1String("points"));
    if (!pointsValue.isArray()) {
        setError(error, QStringLiteral("\"points\" must be an array of control points"));
        return std::nullopt;
    }
    std::vector<TfPoint> points;
    const QJsonArray pointArray = pointsValue.toArray();
    for (qsizetype i = 0; i < pointArray.size(); ++i) {
        TfPoint p;
        if (!readPoint(pointArray.at(i), QStringLiteral("points[%1]").arg(i), &p, error))
            return std::nullopt;
        points.push_back(p);
    }

    std::vector<StiffnessPoint> stiffness;
    const QJsonValue stiffnessValue = root.value(QLatin1String("stiffness"));
    if (!stiffnessValue.isUndefined()) {
        if (!stiffnessValue.isArray()) {
            setError(error, QStringLiteral("\"stiffness\" must be an array of {value, stiffness}"));
            return std::nullopt;
        }
        const QJsonArray arr = stiffnessValue.toArray();
        for (qsizetype i = 0; i < arr.size(); ++i) {
            const QString where = QStringLiteral("stiffness[%1]").arg(i);
            if (!arr.at(i).isObject()) {
                setError(error, QStringLiteral("%1: expected an object").arg(where));
                return std::nullopt;
            }
            StiffnessPoint s;
            const QJsonObject o = arr.at(i).toObject();
            if (!readNumber(o, "value", where, -1e300, 1e300, &s.value, error)
                || !readNumber(o, "stiffness", where, 0.0, 1.0, &s.stiffness, error))
                return std::nullopt;
            stiffness.push_back(s);
        }
    }

    TransferFunction tf;
    tf.setPoints(std::move(points));
    tf.setStiffnessCurve(std::move(stiffness));
    return tf;
}

QByteArray TransferFunction::toJson() const
{
    QJsonArray points;
    for (const TfPoint &p : m_points) {
        points.append(QJsonObject {
            { QStringLiteral("value"), p.value },
            { QStringLiteral("color"), QJsonArray { double(p.color.r), double(p.color.g), double(p.color.b) } },
            { QStringLiteral("opacity"), p.opacity },
        });
    }
    QJsonArray stiffness;
    for (const StiffnessPoint &s : m_stiffness)
        stiffness.append(
            QJsonObject { { QStringLiteral("value"), s.value }, { QStringLiteral("stiffness"), s.stiffness } });
    const QJsonObject root {
        { QStringLiteral("format"), QLatin1String(kFormat) },
        { QStringLiteral("version"), kJsonVersion },
        { QStringLiteral("points"), points },
        { QStringLiteral("stiffness"), stiffness },
    };
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<TransferFunction> TransferFunction::loadFromFile(const QString &path, QString *error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        setError(error, QStringLiteral("%1: cannot open: %2").arg(path, file.errorString()));
        return std::nullopt;
    }
    if (file.size() > kMaxFileBytes) {
        setError(error, QStringLiteral("%1: %2 bytes is too large for a transfer function").arg(path).arg(file.size()));
        return std::nullopt;
    }
    QString reason;
    auto tf = fromJson(file.readAll(), &reason);
    if (!tf) {
        setError(error, QStringLiteral("%1: %2").arg(path, reason));
        qCWarning(lcTransferFunction).noquote() << "cannot load transfer function" << path << reason;
    }
    return tf;
}

bool TransferFunction::saveToFile(const QString &path, QString *error) const
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        setError(error, QStringLiteral("%1: cannot open for writing: %2").arg(path, file.errorString()));
        return false;
    }
    const QByteArray bytes = toJson();
    if (file.write(bytes) != bytes.size() || !commitSaveFile(file)) {
        setError(error, QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()));
        return false;
    }
    return true;
}

} // namespace palpate
