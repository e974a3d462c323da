// SPDX-License-Identifier: MIT
#include "core/tf/tfpresets.h"

#include "core/tf/tflogging.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>

namespace palpate {

namespace {

const QString kPresetDir = QStringLiteral(":/presets");

QString presetPath(const QString &id)
{
    return kPresetDir + QLatin1Char('/') + id + QStringLiteral(".json");
}

} // namespace

std::vector<TfPresetInfo> TfPresets::list()
{
    std::vector<TfPresetInfo> out;
    out.push_back({ QLatin1String(kAutomaticId), QStringLiteral("Automatic (2nd–98th percentile)"), QString(),
        QStringLiteral("A ramp over the 2nd to 98th percentile of this volume's histogram.") });
    // Sorted by file name, so CT presets come before MR ones and the order is stable across builds.
    const QStringList files = QDir(kPresetDir).entryList({ QStringLiteral("*.json") }, QDir::Files, QDir::Name);
    for (const QString &file : files) {
        const QString id = file.chopped(5);
        QFile f(presetPath(id));
        if (!f.open(QIODevice::ReadOnly)) {
            qCWarning(lcTransferFunction) << "cannot open preset resource" << f.fileName();
            continue;
        }
        const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
        TfPresetInfo info { id, o.value(QLatin1String("name")).toString(id),
            o.value(QLatin1String("modality")).toString(), o.value(QLatin1String("description")).toString() };
        out.push_back(std::move(info));
    }
    return out;
}

std::optional<TransferFunction> TfPresets::load(const QString &id, const Histogram &histogram, QString *error)
{
    if (id == QLatin1String(kAutomaticId))
        return TransferFunction::defaultRamp(histogram);
    if (id.isEmpty() || id.contains(QLatin1Char('/'))) {
        if (error)
            *error = QStringLiteral("no transfer-function preset \"%1\"").arg(id);
        return std::nullopt;
    }
    if (!QFile::exists(presetPath(id))) {
        if (error)
            *error = QStringLiteral("no transfer-function preset \"%1\"").arg(id);
        return std::nullopt;
    }
    return TransferFunction::loadFromFile(presetPath(id), error);
}

} // namespace palpate
