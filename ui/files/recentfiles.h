// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QStringList>

class QMenu;

namespace palpate {

// File ▸ Open Recent: the last opened volumes and sessions, newest first, kept in QSettings ("recentFiles").
class RecentFiles : public QObject
{
    Q_OBJECT
public:
    static constexpr int kMaxEntries = 10;

    explicit RecentFiles(QObject *parent = nullptr);

    QStringList files() const;
    void add(const QString &path); // moves it to the front; phantoms and paths alike
    void clear();
    // A menu that lists the entries each time it opens; choosing one emits openRequested.
    QMenu *createMenu(QWidget *parent);

Q_SIGNALS:
    void openRequested(const QString &path);
    void changed();
};

} // namespace palpate
