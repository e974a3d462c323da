// SPDX-License-Identifier: MIT
#include "ui/files/filedrophandler.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QMimeData>
#include <QTimer>
#include <QUrl>
#include <QWidget>

namespace palpate {

namespace {

QString firstLocalPath(const QMimeData *mime)
{
    if (!mime || !mime->hasUrls())
        return {};
    for (const QUrl &url : mime->urls())
        if (url.isLocalFile())
            return url.toLocalFile();
    return {};
}

} // namespace

FileDropHandler::FileDropHandler(QWidget *target, Opener openVolume, Opener openSession)
    : QObject(target), m_openVolume(std::move(openVolume)), m_openSession(std::move(openSession))
{
    setObjectName(QStringLiteral("fileDropHandler"));
    target->setAcceptDrops(true);
    target->installEventFilter(this);
}

bool FileDropHandler::isSessionPath(const QString &path)
{
    return path.endsWith(QStringLiteral(".palpate"), Qt::CaseInsensitive);
}

bool FileDropHandler::eventFilter(QObject *watched, QEvent *event)
{
    if (event->type() == QEvent::DragEnter || event->type() == QEvent::DragMove) {
        auto *e = static_cast<QDropEvent *>(event);
        if (!firstLocalPath(e->mimeData()).isEmpty()) {
            e->acceptProposedAction();
            return true;
        }
    } else if (event->type() == QEvent::Drop) {
        auto *e = static_cast<QDropEvent *>(event);
        const QString path = firstLocalPath(e->mimeData());
        if (!path.isEmpty()) {
            e->acceptProposedAction();
            // After the drop returns: opening shows progress and message boxes, which must not run inside the
            // drag-and-drop event loop of the source application.
            QTimer::singleShot(0, this, [this, path] { (isSessionPath(path) ? m_openSession : m_openVolume)(path); });
            return true;
        }
    }
    return QObject::eventFilter(watched, event);
}

} // namespace palpate
