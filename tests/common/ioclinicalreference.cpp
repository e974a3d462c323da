// SPDX-License-Identifier: MIT
#include "ioclinicalreference.h"

#include <QFileInfo>
#include <QProcess>

namespace palpate::test {

QString pydicomTestFiles() { return QStringLiteral("/usr/lib/python3/dist-packages/pydicom/data/test_files"); }
QString mricronTemplates() { return QStringLiteral("/usr/share/mricron/templates"); }

QJsonDocument runPythonReference(const QString &script, const QStringList &args, QString *why)
{
    const QString python = QStringLiteral("/usr/bin/python3");
    if (!QFileInfo(python).isExecutable()) {
        *why = QStringLiteral("/usr/bin/python3 is not installed");
        return {};
    }
    QProcess p;
    p.start(python, QStringList{script} + args);
    if (!p.waitForFinished(60000) || p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        *why = QStringLiteral("%1 failed: %2").arg(script, QString::fromLocal8Bit(p.readAllStandardError()).left(400));
        return {};
    }
    QJsonParseError err;
    QJsonDocument doc = QJsonDocument::fromJson(p.readAllStandardOutput(), &err);
    if (doc.isNull())
        *why = QStringLiteral("%1 printed no JSON: %2").arg(script, err.errorString());
    return doc;
}

} // namespace palpate::test
