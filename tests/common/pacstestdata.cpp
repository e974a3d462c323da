// SPDX-License-Identifier: MIT
#include "common/pacstestdata.h"

#include <QJsonObject>

namespace palpate::test {

QStringList PacsTestData::pydicomFiles()
{
    QStringList out;
    for (const char *name : {"CT_small.dcm", "MR_small.dcm", "rtdose.dcm"})
        out << pydicomTestFiles() + QLatin1Char('/') + QLatin1String(name);
    return out;
}

ReferenceRun PacsTestData::generate(const QString &script, const QString &folder, int instances)
{
    ReferenceRun run = runPythonReference(script, {folder, QString::number(instances)});
    if (run.ok()) {
        const QJsonObject o = run.json.object();
        ctFolder = folder;
        ctStudyUid = o.value(QStringLiteral("study_uid")).toString();
        ctSeriesUid = o.value(QStringLiteral("series_uid")).toString();
        ctInstances = o.value(QStringLiteral("instances")).toInt();
    }
    return run;
}

} // namespace palpate::test
