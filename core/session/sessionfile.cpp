// SPDX-License-Identifier: MIT
#include "core/session/sessionfile.h"

#include "core/deform/deformationstatefile.h"
#include "core/io/savefilecommit.h"
#include "core/io/volumeloader.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QSaveFile>

namespace palpate {

namespace {

bool isPath(const QString &source)
{
    return !source.isEmpty() && !isPhantomSource(source);
}

} // namespace

QString SessionFile::deformationPathFor(const QString &sessionPath)
{
    const QFileInfo info(sessionPath);
    return info.dir().filePath(info.completeBaseName() + QStringLiteral(".deformation.nrrd"));
}

QString SessionFile::relativePath(const QString &sessionPath, const QString &target)
{
    if (!isPath(target))
        return target;
    return QFileInfo(sessionPath).absoluteDir().relativeFilePath(QFileInfo(target).absoluteFilePath());
}

QString SessionFile::resolvePath(const QString &sessionPath, const QString &stored)
{
    if (!isPath(stored) || QDir::isAbsolutePath(stored))
        return stored;
    return QDir::cleanPath(QFileInfo(sessionPath).absoluteDir().filePath(stored));
}

bool SessionFile::save(const QString &path, const Session &session, const DeformationState *deformation, QString *error)
{
    Session out = session;
    out.volumeSource = relativePath(path, session.volumeSource);
    out.deformationFile.clear();
    const QString statePath = deformationPathFor(path);
    if (deformation)
        out.deformationFile = relativePath(path, statePath);
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    // The session is written and flushed to its temporary file before the state file is replaced, so a folder
    // that cannot take it (full, read-only, missing) fails before either old file is touched. commitSaveFile, not
    // commit(): Qt 6.4's commit() drops a failing flush and would commit an empty session over the old one.
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly))
        return fail(QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()));
    const QByteArray json = out.toJson();
    if (file.write(json) != json.size() || !file.flush())
        return fail(QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()));
    if (deformation && !DeformationStateFile::save(statePath, *deformation, error))
        return false;
    if (!commitSaveFile(file))
        return fail(QStringLiteral("%1: cannot write: %2").arg(path, file.errorString()));
    return true;
}

std::optional<Session> SessionFile::load(const QString &path, QString *error)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot open: %2").arg(path, file.errorString());
        return std::nullopt;
    }
    constexpr qint64 kMaxBytes = 64 << 20; // a session is a few kB; window state is the largest part
    if (file.size() > kMaxBytes) {
        if (error)
            *error = QStringLiteral("%1: %2 bytes is too large for a session").arg(path).arg(file.size());
        return std::nullopt;
    }
    QString reason;
    std::optional<Session> s = Session::fromJson(file.readAll(), &reason);
    if (!s) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, reason);
        return std::nullopt;
    }
    s->volumeSource = resolvePath(path, s->volumeSource);
    if (!s->deformationFile.isEmpty())
        s->deformationFile = resolvePath(path, s->deformationFile);
    return s;
}

} // namespace palpate
