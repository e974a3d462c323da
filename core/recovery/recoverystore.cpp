// SPDX-License-Identifier: MIT
#include "core/recovery/recoverystore.h"
#include "core/io/savefilecommit.h"

#include "core/deform/deformationstatefile.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QSaveFile>
#include <QStandardPaths>

#include <algorithm>

namespace palpate {

Q_LOGGING_CATEGORY(lcRecovery, "palpate.recovery")

namespace {

constexpr auto kIndexName = "session.json";
constexpr auto kLockName = "lock";

// A lock that counts as stale only when its process is gone, never by age: a session may run for days.
std::unique_ptr<QLockFile> tryLock(const QString &folder)
{
    auto lock = std::make_unique<QLockFile>(QDir(folder).filePath(QLatin1String(kLockName)));
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0))
        return nullptr;
    return lock;
}

} // namespace

QString RecoveryStore::defaultRoot()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("recovery"));
}

RecoveryStore::RecoveryStore(QString root) : m_root(std::move(root)) { }

RecoveryStore::~RecoveryStore() = default;

bool RecoveryStore::open(QString *error)
{
    if (m_lock)
        return true;
    const QString name = QStringLiteral("session-%1-%2")
                             .arg(QCoreApplication::applicationPid())
                             .arg(QDateTime::currentMSecsSinceEpoch());
    const QString folder = QDir(m_root).filePath(name);
    if (!QDir().mkpath(folder)) {
        *error = QStringLiteral("%1: cannot create the recovery folder").arg(folder);
        return false;
    }
    m_lock = tryLock(folder);
    if (!m_lock) {
        *error = QStringLiteral("%1: cannot take the recovery lock").arg(folder);
        return false;
    }
    m_folder = folder;
    return true;
}

bool RecoveryStore::save(const RecoverySnapshot &snapshot, QString *error)
{
    if (!m_lock) {
        *error = QStringLiteral("the recovery folder is not open");
        return false;
    }
    const QDir dir(m_folder);
    const QString stateName = QStringLiteral("deformation-%1.nrrd").arg(++m_generation);
    if (!DeformationStateFile::save(dir.filePath(stateName), snapshot.deformation, error))
        return false;
    QSaveFile index(dir.filePath(QLatin1String(kIndexName)));
    const QByteArray json = snapshot.toJson(stateName);
    if (!index.open(QIODevice::WriteOnly) || index.write(json) != json.size() || !commitSaveFile(index)) {
        *error = QStringLiteral("%1: %2").arg(index.fileName(), index.errorString());
        QFile::remove(dir.filePath(stateName));
        return false;
    }
    if (!m_stateFile.isEmpty())
        QFile::remove(dir.filePath(m_stateFile));
    m_stateFile = stateName;
    return true;
}

void RecoveryStore::clear()
{
    if (!m_lock)
        return;
    const QDir dir(m_folder);
    QFile::remove(dir.filePath(QLatin1String(kIndexName))); // first: a folder without an index holds nothing
    if (!m_stateFile.isEmpty())
        QFile::remove(dir.filePath(m_stateFile));
    m_stateFile.clear();
}

void RecoveryStore::discard()
{
    if (!m_lock)
        return;
    clear();
    m_lock->unlock();
    m_lock.reset();
    QDir(m_folder).removeRecursively();
    m_folder.clear();
}

void RecoveryStore::release()
{
    if (!m_lock)
        return;
    m_lock->unlock(); // removes the lock file
    m_lock.reset();
    m_folder.clear();
}

QStringList RecoveryStore::orphans() const
{
    QStringList out;
    QDir root(m_root);
    QFileInfoList dirs = root.entryInfoList(
        { QStringLiteral("session-*") }, QDir::Dirs | QDir::NoDotAndDotDot, QDir::Time | QDir::Reversed);
    for (const QFileInfo &d : dirs) {
        const QString folder = d.absoluteFilePath();
        if (folder == QFileInfo(m_folder).absoluteFilePath())
            continue;
        std::unique_ptr<QLockFile> lock = tryLock(folder);
        if (!lock)
            continue; // a live session's
        if (QFileInfo::exists(QDir(folder).filePath(QLatin1String(kIndexName)))) {
            out << folder;
        } else {
            lock->unlock();
            QDir(folder).removeRecursively(); // died before there was anything to keep
        }
    }
    return out;
}

std::optional<RecoverySnapshot> RecoveryStore::load(const QString &folder, QString *error)
{
    const QString indexPath = QDir(folder).filePath(QLatin1String(kIndexName));
    QFile index(indexPath);
    if (!index.open(QIODevice::ReadOnly)) {
        *error = QStringLiteral("%1: %2").arg(indexPath, index.errorString());
        return std::nullopt;
    }
    if (index.size() > (1 << 20)) {
        *error = QStringLiteral("%1: too large for a recovery index").arg(indexPath);
        return std::nullopt;
    }
    QString stateName, why;
    std::optional<RecoverySnapshot> s = RecoverySnapshot::fromJson(index.readAll(), &stateName, &why);
    if (!s) {
        *error = QStringLiteral("%1: %2").arg(indexPath, why);
        return std::nullopt;
    }
    std::optional<DeformationState> state = DeformationStateFile::load(QDir(folder).filePath(stateName), error);
    if (!state)
        return std::nullopt;
    s->deformation = std::move(*state);
    return s;
}

bool RecoveryStore::remove(const QString &folder)
{
    std::unique_ptr<QLockFile> lock = tryLock(folder);
    if (!lock)
        return false;
    lock->unlock();
    const bool ok = QDir(folder).removeRecursively();
    if (!ok)
        qCWarning(lcRecovery) << "cannot remove" << folder;
    return ok;
}

} // namespace palpate
