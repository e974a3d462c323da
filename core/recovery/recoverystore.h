// SPDX-License-Identifier: MIT
#pragma once

#include "core/recovery/recoverysnapshot.h"

#include <QLockFile>
#include <QString>
#include <QStringList>

#include <memory>
#include <optional>

namespace palpate {

// The recovery files of one running Palpate and the orphans of those that died.
//
// Layout: <root>/session-<pid>-<msecs>/ holds a QLockFile "lock" (held while that process runs), "session.json"
// (RecoverySnapshot::toJson) and the deformation state it names ("deformation-<n>.nrrd"). Every file goes through
// QSaveFile; the state is written under a new name before the index that points at it, so a crash at any moment
// leaves either the previous or the new snapshot, whole. A clean exit removes the folder. A folder whose lock
// nobody holds (its process is gone: QLockFile checks the PID) is an orphan: the work of a crashed session.
//
// The root is QStandardPaths::AppDataLocation/recovery unless the owner passes another (tests pass a temporary one).
class RecoveryStore
{
public:
    static QString defaultRoot();

    explicit RecoveryStore(QString root = defaultRoot());
    ~RecoveryStore(); // keeps the files: call discard() on a clean exit

    // Creates this process's folder and takes its lock. False with *error when the folder cannot be made.
    bool open(QString *error);
    bool isOpen() const { return m_lock != nullptr; }
    QString folder() const { return m_folder; }

    // Replaces the snapshot atomically. False with the path and reason in *error (the previous one stays).
    bool save(const RecoverySnapshot &snapshot, QString *error);
    // Removes the snapshot but keeps the folder and lock (nothing worth recovering right now).
    void clear();
    // Clean exit: removes the folder with everything in it.
    void discard();
    // The session ends without a chance to ask the user (SIGTERM at logout): keeps the snapshot and removes the
    // lock, so the next start finds the work as an orphan and offers it.
    void release();

    // Folders of dead sessions that hold a snapshot, oldest first. Folders of dead sessions without one are
    // removed on the way.
    QStringList orphans() const;
    // Reads an orphan's snapshot. Nothing, with *error, when it is damaged.
    static std::optional<RecoverySnapshot> load(const QString &folder, QString *error);
    // Removes an orphan (after it was restored or declined), unless another process has claimed it meanwhile.
    static bool remove(const QString &folder);

private:
    QString m_root;
    QString m_folder;
    std::unique_ptr<QLockFile> m_lock;
    int m_generation = 0;
    QString m_stateFile; // the state file the current index names
};

} // namespace palpate
