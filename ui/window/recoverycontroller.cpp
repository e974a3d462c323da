// SPDX-License-Identifier: MIT
#include "ui/window/recoverycontroller.h"

#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "core/tf/initialtransferfunction.h"

#include <QDateTime>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QPushButton>

namespace palpate {

Q_LOGGING_CATEGORY(lcRecoveryUi, "palpate.recovery.ui")

RecoveryController *RecoveryController::install(MainWindow *window, const QString &root)
{
    auto *c = new RecoveryController(window, root);
    c->offerRestore();
    c->saveNow();
    return c;
}

RecoveryController::RecoveryController(MainWindow *window, const QString &root)
    : QObject(window), m_window(window), m_store(root)
{
    setObjectName(QStringLiteral("recoveryController"));
    m_prompt = [this](const RecoverySnapshot &s, const QString &folder) { return askWithMessageBox(s, folder); };
    m_errorReport = [this](const QString &message) {
        QMessageBox fail(QMessageBox::Warning, tr("Cannot restore"), message, QMessageBox::Ok, m_window);
        fail.setObjectName(QStringLiteral("recoveryErrorBox"));
        fail.exec();
    };
    QString error;
    if (!m_store.open(&error)) {
        m_lastError = error;
        qCWarning(lcRecoveryUi).noquote() << "crash recovery is off:" << error;
        return;
    }
    m_timer.setSingleShot(true);
    m_timer.setInterval(kSaveDelayMs);
    connect(&m_timer, &QTimer::timeout, this, [this] { saveNow(); });
    Workspace *ws = window->workspace();
    // A stroke ends with one undo command: save at once. Undo and redo move the index too.
    connect(ws->undoStack(), &QUndoStack::indexChanged, this, [this] { saveNow(); });
    connect(ws, &Workspace::deformationChanged, this, &RecoveryController::scheduleSave);
    connect(ws, &Workspace::deformationReplaced, this, &RecoveryController::scheduleSave);
    connect(ws, &Workspace::transferFunctionChanged, this, &RecoveryController::scheduleSave);
    connect(ws, &Workspace::volumeChanged, this, &RecoveryController::scheduleSave);
}

RecoveryController::~RecoveryController()
{
    if (m_keep)
        m_store.release();
    else
        m_store.discard();
}

void RecoveryController::keepForNextStart()
{
    saveNow();
    m_keep = true;
}

void RecoveryController::scheduleSave()
{
    if (m_store.isOpen() && !m_timer.isActive() && !m_restoring)
        m_timer.start(); // not restarted by later edits: a long drag is saved every kSaveDelayMs
}

bool RecoveryController::hasWorkToKeep() const
{
    const Workspace *ws = m_window->workspace();
    const ConstVolumePtr v = ws->volume();
    if (!v)
        return false;
    // The workspace opens a volume with initialTransferFunction(): only a TF edited since then is work.
    return !ws->deformation().field().isZero() || !ws->deformation().strokes().isEmpty()
        || !(ws->transferFunction() == initialTransferFunction(*v));
}

bool RecoveryController::saveNow(QString *error)
{
    m_timer.stop();
    if (!m_store.isOpen() || m_restoring)
        return false;
    if (!hasWorkToKeep()) {
        m_store.clear();
        return true;
    }
    const Workspace *ws = m_window->workspace();
    RecoverySnapshot s;
    s.source = ws->source();
    s.loadOptions = ws->loadOptions();
    s.loadOptions.progress = {};
    s.transferFunction = ws->transferFunction();
    s.deformation = ws->deformation().state();
    QString why;
    if (!m_store.save(s, &why)) {
        // Reported, not fatal: the session goes on; the previous snapshot (if any) stays whole.
        m_lastError = why;
        qCWarning(lcRecoveryUi).noquote() << "cannot write the recovery file:" << why;
        if (error)
            *error = why;
        return false;
    }
    m_lastError.clear();
    return true;
}

RecoveryController::Answer RecoveryController::askWithMessageBox(const RecoverySnapshot &s, const QString &folder)
{
    const QString name = s.source.startsWith(u"phantom:") ? s.source : QFileInfo(s.source).fileName();
    const int strokes = s.deformation.strokes.userStrokeCount();
    const QString work = strokes == 1   ? tr("1 stroke")
        : strokes > 1                   ? tr("%1 strokes").arg(strokes)
        : !s.deformation.field.isZero() ? tr("a deformation")
                                        : tr("an edited transfer function");
    QMessageBox box(QMessageBox::Question, tr("Restore unsaved work?"),
        tr("Palpate did not exit cleanly. Restore the work on %1 (%2) from %3?")
            .arg(name, work, QFileInfo(folder).lastModified().toString(Qt::TextDate)),
        QMessageBox::NoButton, m_window);
    box.setObjectName(QStringLiteral("recoveryPrompt"));
    box.setInformativeText(tr("The volume is loaded again from %1.").arg(s.source));
    QPushButton *restoreButton = box.addButton(tr("&Restore"), QMessageBox::AcceptRole);
    restoreButton->setObjectName(QStringLiteral("recoveryRestoreButton"));
    QPushButton *discardButton = box.addButton(tr("&Discard"), QMessageBox::DestructiveRole);
    discardButton->setObjectName(QStringLiteral("recoveryDiscardButton"));
    box.setDefaultButton(restoreButton);
    box.exec();
    return box.clickedButton() == restoreButton ? Answer::Restore : Answer::Discard;
}

bool RecoveryController::offerRestore()
{
    const QStringList orphans = m_store.orphans();
    for (auto it = orphans.rbegin(); it != orphans.rend(); ++it) {
        QString error;
        const std::optional<RecoverySnapshot> s = RecoveryStore::load(*it, &error);
        if (!s) {
            qCWarning(lcRecoveryUi).noquote() << "unreadable recovery files removed:" << error;
            RecoveryStore::remove(*it);
            continue;
        }
        if (m_prompt(*s, *it) != Answer::Restore) {
            RecoveryStore::remove(*it);
            continue;
        }
        if (!restore(*s, &error)) {
            m_lastError = error;
            qCWarning(lcRecoveryUi).noquote() << "restore failed:" << error;
            m_errorReport(error);
            continue; // kept: the volume may be reachable next time (an unmounted disk)
        }
        RecoveryStore::remove(*it);
        return true;
    }
    return false;
}

bool RecoveryController::restore(const RecoverySnapshot &snapshot, QString *error)
{
    m_restoring = true;
    const LoadResult r = m_window->openVolumeQuietly(snapshot.source, snapshot.loadOptions);
    if (!r.ok()) {
        m_restoring = false;
        *error = r.message();
        return false;
    }
    Workspace *ws = m_window->workspace();
    ws->setTransferFunction(snapshot.transferFunction);
    QString why;
    const bool ok = ws->setDeformationState(snapshot.deformation, &why);
    m_restoring = false;
    if (!ok) {
        *error = QStringLiteral("%1: the recovered deformation does not fit the volume: %2").arg(snapshot.source, why);
        return false;
    }
    saveNow(); // the restored work is this session's now
    return true;
}

} // namespace palpate
