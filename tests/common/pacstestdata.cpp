// SPDX-License-Identifier: MIT
#include "common/pacstestdata.h"

#include "common/ioclinicalreference.h"

#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>

namespace palpate::test {

QStringList PacsTestData::pydicomFiles()
{
    QStringList out;
    for (const char *name : { "CT_small.dcm", "MR_small.dcm", "rtdose.dcm" })
        out << pydicomTestFiles() + QLatin1Char('/') + QLatin1String(name);
    return out;
}

QString PacsTestData::generate(const QString &script, const QString &folder, int instances, bool *absent)
{
    *absent = false;
    const QString python = QStringLiteral("/usr/bin/python3");
    if (!QFileInfo(python).isExecutable()) {
        *absent = true;
        return QStringLiteral("%1 is not installed").arg(python);
    }
    QProcess p;
    p.start(python, { script, folder, QString::number(instances) });
    if (!p.waitForFinished(120000))
        return QStringLiteral("%1 did not finish within 120 s").arg(script);
    const QString err = QString::fromLocal8Bit(p.readAllStandardError());
    if (err.contains(QStringLiteral("ModuleNotFoundError"))) {
        *absent = true;
        return QStringLiteral("python3-pydicom is not installed: %1").arg(err.trimmed());
    }
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return QStringLiteral("%1 failed (exit %2): %3").arg(script).arg(p.exitCode()).arg(err);
    const QJsonObject o = QJsonDocument::fromJson(p.readAllStandardOutput()).object();
    ctFolder = folder;
    ctStudyUid = o.value(QStringLiteral("study_uid")).toString();
    ctSeriesUid = o.value(QStringLiteral("series_uid")).toString();
    ctInstances = o.value(QStringLiteral("instances")).toInt();
    if (ctSeriesUid.isEmpty() || ctInstances != instances)
        return QStringLiteral("%1 did not print the series it wrote").arg(script);
    return {};
}

} // namespace palpate::test
