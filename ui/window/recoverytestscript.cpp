// SPDX-License-Identifier: MIT
#include "ui/window/recoverytestscript.h"

#include "core/deform/deformationstatefile.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include <QFile>
#include <QTimer>
#include <QUndoCommand>

#include <cstdio>

namespace palpate {

namespace {

// A stroke that has already been applied when pushed; undo/redo replay its delta.
class ScriptStrokeCommand : public QUndoCommand
{
public:
    ScriptStrokeCommand(Workspace *ws, DeformationDelta delta, const QString &text)
        : QUndoCommand(text), m_ws(ws), m_delta(std::move(delta))
    {
    }
    void redo() override
    {
        if (m_done)
            m_ws->applyDeformationDelta(m_delta);
        m_done = true;
    }
    void undo() override { m_ws->revertDeformationDelta(m_delta); }

private:
    Workspace *m_ws;
    DeformationDelta m_delta;
    bool m_done = false;
};

bool numbers(const QStringList &parts, int count, double *out)
{
    if (parts.size() != count + 1)
        return false;
    for (int i = 0; i < count; ++i) {
        bool ok = false;
        out[i] = parts[i + 1].toDouble(&ok);
        if (!ok)
            return false;
    }
    return true;
}

} // namespace

void RecoveryTestScript::runFromEnvironment(MainWindow *window)
{
    const QString path = qEnvironmentVariable("PALPATE_TEST_SCRIPT");
    if (path.isEmpty())
        return;
    QTimer::singleShot(0, window, [window, path] {
        QFile f(path);
        QString error;
        if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
            error = QStringLiteral("%1: %2").arg(path, f.errorString());
        else if (run(window, QString::fromUtf8(f.readAll()).split(QLatin1Char('\n')), &error))
            return;
        std::fprintf(stderr, "palpate: test script: %s\n", qPrintable(error));
    });
}

bool RecoveryTestScript::run(MainWindow *window, const QStringList &lines, QString *error)
{
    Workspace *ws = window->workspace();
    for (int n = 0; n < lines.size(); ++n) {
        const QString line = lines[n].section(QLatin1Char('#'), 0, 0).trimmed();
        if (line.isEmpty())
            continue;
        const QStringList parts = line.split(QLatin1Char(' '), Qt::SkipEmptyParts);
        const QString &cmd = parts.front();
        const QString arg = parts.size() == 2 ? parts[1] : QString();
        double v[7];
        bool ok = true;
        QString why;
        if (cmd == u"grab" && numbers(parts, 7, v)) {
            DeformationDelta d = ws->grab(glm::dvec3(v[0], v[1], v[2]), v[3], glm::dvec3(v[4], v[5], v[6]));
            ws->undoStack()->push(new ScriptStrokeCommand(ws, std::move(d), QStringLiteral("Grab")));
        } else if (cmd == u"push" && numbers(parts, 4, v)) {
            DeformationDelta d = ws->push(glm::dvec3(v[0], v[1], v[2]), v[3]);
            ws->undoStack()->push(new ScriptStrokeCommand(ws, std::move(d), QStringLiteral("Push")));
        } else if (cmd == u"undo" && parts.size() == 1) {
            ws->undoStack()->undo();
        } else if (cmd == u"redo" && parts.size() == 1) {
            ws->undoStack()->redo();
        } else if (cmd == u"tf" && !arg.isEmpty()) {
            const auto tf = TransferFunction::loadFromFile(arg, &why);
            ok = tf.has_value();
            if (ok)
                ws->setTransferFunction(*tf);
        } else if (cmd == u"save-state" && !arg.isEmpty()) {
            ok = DeformationStateFile::save(arg, ws->deformation().state(), &why);
        } else if (cmd == u"touch" && !arg.isEmpty()) {
            QFile f(arg);
            ok = f.open(QIODevice::WriteOnly) && f.write("done\n") == 5;
            why = f.errorString();
        } else if (cmd == u"quit" && parts.size() == 1) {
            window->close();
        } else {
            ok = false;
            why = QStringLiteral("unknown command or wrong arguments");
        }
        if (!ok) {
            *error = QStringLiteral("line %1 \"%2\": %3").arg(n + 1).arg(line, why);
            return false;
        }
    }
    return true;
}

} // namespace palpate
