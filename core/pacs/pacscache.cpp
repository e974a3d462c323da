// SPDX-License-Identifier: MIT
#include "core/pacs/pacscache.h"

#include "core/pacs/pacsfindresponse.h"

#include <QDir>
#include <QStandardPaths>

namespace palpate {

PacsCache::PacsCache(QString root) : m_root(std::move(root)) { }

QString PacsCache::defaultRoot()
{
    return QStandardPaths::writableLocation(QStandardPaths::CacheLocation) + QStringLiteral("/pacs");
}

QString PacsCache::seriesFolder(const QString &seriesUid) const
{
    Q_ASSERT(PacsFindResponse::isValidUid(seriesUid));
    return QDir(m_root).filePath(seriesUid);
}

QString PacsCache::partialFolder(const QString &seriesUid) const
{
    return seriesFolder(seriesUid) + QStringLiteral(".partial");
}

bool PacsCache::hasSeries(const QString &seriesUid) const
{
    return PacsFindResponse::isValidUid(seriesUid) && QDir(seriesFolder(seriesUid)).exists();
}

QString PacsCache::begin(const QString &seriesUid, QString *error)
{
    if (!PacsFindResponse::isValidUid(seriesUid)) {
        *error = QStringLiteral("\"%1\" is not a DICOM UID").arg(seriesUid);
        return {};
    }
    const QString partial = partialFolder(seriesUid);
    QDir(partial).removeRecursively();
    if (!QDir().mkpath(partial)) {
        *error = QStringLiteral("cannot create the cache folder %1").arg(partial);
        return {};
    }
    return partial;
}

bool PacsCache::commit(const QString &seriesUid, QString *error)
{
    const QString folder = seriesFolder(seriesUid);
    if (QDir(folder).exists() && !QDir(folder).removeRecursively()) {
        *error = QStringLiteral("cannot replace the cached copy in %1").arg(folder);
        return false;
    }
    if (!QDir().rename(partialFolder(seriesUid), folder)) {
        *error = QStringLiteral("cannot move the retrieved series into %1").arg(folder);
        return false;
    }
    return true;
}

void PacsCache::discard(const QString &seriesUid)
{
    if (PacsFindResponse::isValidUid(seriesUid))
        QDir(partialFolder(seriesUid)).removeRecursively();
}

} // namespace palpate
