// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsretriever.h"
#include "core/pacs/pacsserver.h"

#include <QFutureWatcher>
#include <QList>
#include <QObject>

#include <atomic>
#include <memory>

namespace palpate {

// Retrieves one or more series (a series, or every series of a study) one after the other on a worker thread.
// Progress arrives on the GUI thread; cancel() stops at the next instance, and the series being fetched leaves
// nothing behind (PacsRetriever is all or nothing). Series that were complete before a cancel or a failure stay
// in the cache: each is whole.
class PacsRetrieveJob : public QObject
{
    Q_OBJECT
public:
    struct Item
    {
        PacsRetrieveRequest request;
        QString label; // "Series 3: Generated CT ball"
    };

    explicit PacsRetrieveJob(QObject *parent = nullptr);
    ~PacsRetrieveJob() override; // cancels and waits for the worker

    void start(const PacsServer &server, QList<Item> items);
    void cancel();
    bool isRunning() const;
    // Blocks until the worker has finished (after cancel(): within one instance, or the server's timeout).
    void waitForFinished();

Q_SIGNALS:
    // item: 0-based index of the series being fetched.
    void progress(int item, int items, const QString &label, int received, int expected);
    // One result per item that was attempted; the last one says why the job stopped when it did not succeed.
    void finished(const QList<palpate::PacsRetrieveResult> &results);

private:
    QFutureWatcher<QList<PacsRetrieveResult>> m_watcher;
    std::shared_ptr<std::atomic<bool>> m_cancel;
};

} // namespace palpate
