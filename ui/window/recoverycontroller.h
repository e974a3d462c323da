// SPDX-License-Identifier: MIT
#pragma once

#include "core/recovery/recoverystore.h"

#include <QObject>
#include <QTimer>

namespace palpate {

class MainWindow;

// Crash recovery for one main window (DESIGN.md: no failure may lose the user's work). It autosaves the workspace
// (volume source and load options, transfer function, the whole deformation) into a RecoveryStore after every
// stroke — each change of the undo stack's index, the state file is small — and, for edits that do not go
// through the undo stack, at most kSaveDelayMs after them. A clean exit removes the files; after a crash or
// kill the next start finds them and offers to restore (a QMessageBox named "recoveryPrompt").
//
// Environment, for tests and scripted runs: PALPATE_RECOVERY_DIR (the store's root), PALPATE_RECOVERY_ANSWER
// ("restore" or "discard": answers the prompt without showing it) and PALPATE_TEST_SCRIPT (see
// ui/recoverytestscript.h).
class RecoveryController : public QObject
{
    Q_OBJECT
public:
    static constexpr int kSaveDelayMs = 2000;

    // What the app calls once, after its first volume is open: offers to restore a crashed session, starts
    // autosaving, then runs $PALPATE_TEST_SCRIPT if set. The controller is a child of the window.
    static RecoveryController *install(MainWindow *window);

    explicit RecoveryController(MainWindow *window, const QString &root = RecoveryStore::defaultRoot());
    ~RecoveryController() override; // a clean exit: the recovery files go

    // Asks about each crashed session, newest first, until one is restored. Returns true when one was.
    bool offerRestore();
    // Loads the snapshot's volume from its source, then its TF and deformation. False with *error otherwise
    // (the workspace keeps what it had when the volume cannot be loaded).
    bool restore(const RecoverySnapshot &snapshot, QString *error);

    // Writes the snapshot now (or removes it when there is nothing to lose). False with *error when it cannot.
    bool saveNow(QString *error = nullptr);
    QString folder() const { return m_store.folder(); }
    QString lastError() const { return m_lastError; }

private:
    void scheduleSave();
    bool hasWorkToKeep() const;

    MainWindow *m_window;
    RecoveryStore m_store;
    QTimer m_timer;
    QString m_lastError;
    bool m_restoring = false;
};

} // namespace palpate
