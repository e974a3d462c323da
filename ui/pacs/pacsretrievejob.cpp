// SPDX-License-Identifier: MIT
#include "ui/pacs/pacsretrievejob.h"

#include <QPointer>
#include <QtConcurrent>

namespace palpate {

PacsRetrieveJob::PacsRetrieveJob(QObject *parent) : QObject(parent)
{
    connect(&m_watcher, &QFutureWatcher<QList<PacsRetrieveResult>>::finished, this,
        [this] { Q_EMIT finished(m_watcher.result()); });
}

PacsRetrieveJob::~PacsRetrieveJob()
{
    cancel();
    waitForFinished();
}

bool PacsRetrieveJob::isRunning() const
{
    return m_watcher.isRunning();
}

void PacsRetrieveJob::cancel()
{
    if (m_cancel)
        *m_cancel = true;
}

void PacsRetrieveJob::waitForFinished()
{
    m_watcher.waitForFinished();
}

void PacsRetrieveJob::start(const PacsServer &server, QList<Item> items)
{
    Q_ASSERT(!isRunning());
    m_cancel = std::make_shared<std::atomic<bool>>(false);
    const std::shared_ptr<std::atomic<bool>> cancel = m_cancel;
    const QPointer<PacsRetrieveJob> self(this);
    m_watcher.setFuture(QtConcurrent::run([server, items, cancel, self] {
        QList<PacsRetrieveResult> results;
        for (int i = 0; i < items.size(); ++i) {
            const Item &item = items[i];
            auto onProgress = [&](int received, int expected) {
                // Queued to the GUI thread; the job may be gone by then, which QPointer notices there.
                QMetaObject::invokeMethod(
                    qApp,
                    [=, label = item.label, n = int(items.size())] {
                        if (self)
                            Q_EMIT self->progress(i, n, label, received, expected);
                    },
                    Qt::QueuedConnection);
            };
            results.append(
                PacsRetriever(server).retrieveSeries(item.request, onProgress, [&] { return cancel->load(); }));
            if (!results.back().ok())
                break;
        }
        return results;
    }));
}

} // namespace palpate
