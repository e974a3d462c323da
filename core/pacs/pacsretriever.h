// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsserver.h"

#include <QString>

#include <functional>

namespace palpate {

struct PacsRetrieveRequest
{
    QString seriesUid;
    QString studyUid; // looked up by a SERIES-level C-FIND when empty
    int expectedInstances = -1; // from the query's NumberOfSeriesRelatedInstances; looked up when unknown
    QString cacheRoot; // empty: PacsCache::defaultRoot()
};

struct PacsRetrieveResult
{
    QString folder; // the complete series folder; empty unless ok()
    int received = 0;
    int expected = -1;
    bool cancelled = false;
    QString error; // names what happened and how many instances had arrived
    bool ok() const { return error.isEmpty() && !cancelled; }
};

// Retrieves one series into the cache by C-GET, or by C-MOVE into Palpate's own storage SCP (server's
// retrieveMethod). Blocking: run it on a worker thread. All or nothing: the series folder appears only when the
// server reported success, no sub-operation failed and every instance it announced arrived; after a cancel, a
// dropped association, a server that stops or a port that cannot be opened, the partial folder is removed.
class PacsRetriever
{
public:
    // Called from a worker thread (for C-MOVE, the storage SCP's) after each instance and each response; expected
    // is -1 while unknown.
    using Progress = std::function<void(int received, int expected)>;
    // Polled after each instance and each response; for C-MOVE from both the SCP's thread and the caller's.
    using Cancelled = std::function<bool()>;

    explicit PacsRetriever(PacsServer server) : m_server(std::move(server)) { }

    PacsRetrieveResult retrieveSeries(
        const PacsRetrieveRequest &request, const Progress &progress = {}, const Cancelled &cancelled = {}) const;

private:
    PacsServer m_server;
};

} // namespace palpate
