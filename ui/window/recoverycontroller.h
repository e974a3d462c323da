// SPDX-License-Identifier: MIT
#pragma once

#include "core/recovery/recoverystore.h"

#include <QObject>
#include <QTimer>

#include <functional>

namespace palpate {

class MainWindow;

// Crash recovery for one main window (DESIGN.md: no failure may lose the user's work). It autosaves the workspace
// (volume source and load options, transfer function, the whole deformation) into a RecoveryStore after every
// stroke — each change of the undo stack's index, the state file is small — and, for edits that do not go
// through the undo stack, at most kSaveDelayMs after them. It saves only when there is work to lose: strokes,
// a changed field, or a transfer function other than the one the volume opened with. A clean exit removes the
// files; after a crash or kill the next start finds them and offers to restore (a QMessageBox named
// "recoveryPrompt"). A termination the user was not asked about (SIGTERM) keeps them: keepForNextStart().
class RecoveryController : public QObject
{
    Q_OBJECT
public:
    static constexpr int kSaveDelayMs = 2000;

    enum class Answer { Restore, Discard };
    // Asked once per crashed session found, newest first. The default shows the "recoveryPrompt" box.
    using Prompt = std::function<Answer(const RecoverySnapshot &snapshot, const QString &folder)>;
    // Told when a restore the user asked for failed. The default shows the "recoveryErrorBox" box.
    using ErrorReport = std::function<void(const QString &message)>;

    // What the app calls once, after its first volume is open: offers to restore a crashed session, then starts
    // autosaving. The controller is a child of the window.
    static RecoveryController *install(MainWindow *window, const QString &root = RecoveryStore::defaultRoot());

    explicit RecoveryController(MainWindow *window, const QString &root = RecoveryStore::defaultRoot());
    ~RecoveryController() override; // a clean exit: the recovery files go (unless keepForNextStart())

    void setPrompt(Prompt prompt) { m_prompt = std::move(prompt); }
    void setErrorReport(ErrorReport report) { m_errorReport = std::move(report); }

    // Asks about each crashed session, newest first, until one is restored. Returns true when one was.
    bool offerRestore();
    // Loads the snapshot's volume from its source, then its TF and deformation. False with *error otherwise
    // (the workspace keeps what it had when the volume cannot be loaded).
    bool restore(const RecoverySnapshot &snapshot, QString *error);

    // Writes the snapshot now (or removes it when there is nothing to lose). False with *error when it cannot.
    bool saveNow(QString *error = nullptr);
    // The session is ending without the user being asked about unsaved work: saves the snapshot now and, at
    // exit, leaves it (without the lock) for the next start to offer.
    void keepForNextStart();
    bool hasWorkToKeep() const;
    QString folder() const { return m_store.folder(); }
    QString lastError() const { return m_lastError; }

private:
    void scheduleSave();
    Answer askWithMessageBox(const RecoverySnapshot &snapshot, const QString &folder);

    MainWindow *m_window;
    RecoveryStore m_store;
    QTimer m_timer;
    QString m_lastError;
    bool m_restoring = false;
    bool m_keep = false;
    Prompt m_prompt;
    ErrorReport m_errorReport;
};

} // namespace palpate
