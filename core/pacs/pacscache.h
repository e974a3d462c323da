// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace palpate {

// Where retrieved series live: one folder per Series Instance UID under the root (by default the user's cache,
// QStandardPaths::CacheLocation/pacs). A series is fetched into "<uid>.partial" and renamed to "<uid>" only once
// every instance has arrived, so a folder named after a UID is always complete; a ".partial" folder left by a
// crash is removed when that series is fetched again. UIDs are checked (digits and dots) before they name a path.
class PacsCache
{
public:
    explicit PacsCache(QString root = defaultRoot());
    static QString defaultRoot();

    QString root() const { return m_root; }
    QString seriesFolder(const QString &seriesUid) const;
    QString partialFolder(const QString &seriesUid) const;
    bool hasSeries(const QString &seriesUid) const;

    // A fresh, empty partial folder (any stale one removed); empty with *error set when it cannot be made.
    QString begin(const QString &seriesUid, QString *error);
    // The partial folder becomes the series folder (replacing an older copy); false with *error on failure.
    bool commit(const QString &seriesUid, QString *error);
    void discard(const QString &seriesUid);

private:
    QString m_root;
};

} // namespace palpate
