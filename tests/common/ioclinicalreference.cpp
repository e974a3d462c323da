// SPDX-License-Identifier: MIT
#include "ioclinicalreference.h"

#include <QFileInfo>
#include <QProcess>
#include <QRegularExpression>

namespace palpate::test {

QString pydicomTestFiles()
{
    return QStringLiteral("/usr/lib/python3/dist-packages/pydicom/data/test_files");
}
QString mricronTemplates()
{
    return QStringLiteral("/usr/share/mricron/templates");
}

namespace {

ReferenceRun runPython(const QStringList &pythonArgs, const QString &what)
{
    ReferenceRun run;
    const QString python = QStringLiteral("/usr/bin/python3");
    if (!QFileInfo(python).isExecutable()) {
        run.outcome = ReferenceRun::Outcome::Absent;
        run.why = QStringLiteral("/usr/bin/python3 is not installed");
        return run;
    }
    QProcess p;
    p.start(python, pythonArgs);
    if (!p.waitForFinished(120000)) {
        p.kill();
        p.waitForFinished(5000);
        run.why = QStringLiteral("%1 did not finish: %2").arg(what, p.errorString());
        return run;
    }
    const QString err = QString::fromLocal8Bit(p.readAllStandardError());
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0) {
        // Only a module that is not there counts as absent; any other error (an ImportError inside an installed
        // package, a traceback, a crash) is the tool failing.
        static const QRegularExpression missing(QStringLiteral("ModuleNotFoundError: No module named '([^']+)'"));
        const QRegularExpressionMatch m = missing.match(err);
        if (p.exitStatus() == QProcess::NormalExit && m.hasMatch()) {
            run.outcome = ReferenceRun::Outcome::Absent;
            run.why
                = QStringLiteral("%1 needs the python module '%2', which is not installed").arg(what, m.captured(1));
        } else {
            run.why = QStringLiteral("%1 failed (%2): %3")
                          .arg(what,
                              p.exitStatus() == QProcess::NormalExit ? QStringLiteral("exit %1").arg(p.exitCode())
                                                                     : QStringLiteral("crashed"),
                              err.right(600));
        }
        return run;
    }
    QJsonParseError parse;
    run.json = QJsonDocument::fromJson(p.readAllStandardOutput(), &parse);
    if (run.json.isNull()) {
        run.why = QStringLiteral("%1 printed no JSON: %2").arg(what, parse.errorString());
        return run;
    }
    run.outcome = ReferenceRun::Outcome::Ok;
    return run;
}

} // namespace

ReferenceRun runPythonReference(const QString &script, const QStringList &args)
{
    return runPython(QStringList { script } + args, QFileInfo(script).fileName());
}

ReferenceRun runPythonCode(const QString &code, const QStringList &args)
{
    return runPython(QStringList { QStringLiteral("-c"), code } + args, QStringLiteral("python3 -c"));
}

} // namespace palpate::test
