// SPDX-License-Identifier: MIT
#include "ui/files/recentfiles.h"

#include <QFileInfo>
#include <QMenu>
#include <QSettings>

namespace palpate {

namespace {
const QString kKey = QStringLiteral("recentFiles");
}

RecentFiles::RecentFiles(QObject *parent) : QObject(parent)
{
    setObjectName(QStringLiteral("recentFiles"));
}

QStringList RecentFiles::files() const
{
    return QSettings().value(kKey).toStringList();
}

void RecentFiles::add(const QString &path)
{
    if (path.isEmpty())
        return;
    const QString entry = path.startsWith(u"phantom:") ? path : QFileInfo(path).absoluteFilePath();
    QStringList list = files();
    list.removeAll(entry);
    list.prepend(entry);
    while (list.size() > kMaxEntries)
        list.removeLast();
    QSettings().setValue(kKey, list);
    Q_EMIT changed();
}

void RecentFiles::clear()
{
    QSettings().remove(kKey);
    Q_EMIT changed();
}

QMenu *RecentFiles::createMenu(QWidget *parent)
{
    auto *menu = new QMenu(tr("Open &Recent"), parent);
    menu->setObjectName(QStringLiteral("recentMenu"));
    connect(menu, &QMenu::aboutToShow, this, [this, menu] {
        menu->clear();
        const QStringList list = files();
        int n = 0;
        for (const QString &path : list) {
            const QString label = path.startsWith(u"phantom:") ? path : QFileInfo(path).fileName();
            QAction *a = menu->addAction(
                QStringLiteral("&%1 %2").arg(++n % 10).arg(label), this, [this, path] { Q_EMIT openRequested(path); });
            a->setObjectName(QStringLiteral("actionRecent%1").arg(n));
            a->setToolTip(path);
        }
        if (list.isEmpty())
            menu->addAction(tr("(none)"))->setEnabled(false);
        menu->addSeparator();
        QAction *clearAction = menu->addAction(tr("&Clear List"), this, &RecentFiles::clear);
        clearAction->setObjectName(QStringLiteral("actionClearRecent"));
        clearAction->setEnabled(!list.isEmpty());
    });
    return menu;
}

} // namespace palpate
