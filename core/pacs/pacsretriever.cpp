// SPDX-License-Identifier: MIT
#include "core/pacs/pacsretriever.h"

#include "core/pacs/pacsassociation.h"
#include "core/pacs/pacscache.h"
#include "core/pacs/pacsclient.h"
#include "core/pacs/pacsquerykeys.h"
#include "core/pacs/pacsstatus.h"
#include "core/pacs/pacsstoragescp.h"

#include "dcmtk/dcmdata/dctk.h"

#include <QElapsedTimer>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

namespace palpate {

namespace {

QString ofExpected(int received, int expected)
{
    return expected >= 0 ? QStringLiteral("%1 of %2 instances").arg(received).arg(expected)
                         : QStringLiteral("%1 instance%2").arg(received).arg(received == 1 ? "" : "s");
}

} // namespace

PacsRetrieveResult PacsRetriever::retrieveSeries(
    const PacsRetrieveRequest &request, const Progress &progress, const Cancelled &cancelled) const
{
    PacsRetrieveResult result;
    result.expected = request.expectedInstances;
    const bool byMove = m_server.retrieveMethod == PacsServer::RetrieveMethod::Move;
    if (QString why = m_server.validationError(); !why.isEmpty()) {
        result.error = why;
        return result;
    }
    QString studyUid = request.studyUid;
    if (studyUid.isEmpty() || result.expected < 0) {
        const PacsSeriesLookup found = PacsClient(m_server).lookupSeries(request.seriesUid);
        if (!found.ok()) {
            result.error = found.error;
            return result;
        }
        if (studyUid.isEmpty())
            studyUid = found.studyUid;
        if (result.expected < 0)
            result.expected = found.series.instances;
    }

    PacsCache cache(request.cacheRoot.isEmpty() ? PacsCache::defaultRoot() : request.cacheRoot);
    const QString partial = cache.begin(request.seriesUid, &result.error);
    if (partial.isEmpty())
        return result;

    std::atomic<int> expected { result.expected };
    std::atomic<bool> stop { false };
    auto wantsStop = [&] {
        if (!stop && cancelled && cancelled())
            stop = true;
        return stop.load();
    };
    auto report = [&](int received) {
        if (progress)
            progress(received, expected);
    };
    auto onResponse = [&](const RetrieveCounts &counts) {
        if (counts.total() > 0)
            expected = counts.total();
        return !wantsStop();
    };

    PacsAssociation a(m_server);
    std::unique_ptr<PacsStorageScp> scp;
    std::thread scpThread;
    QString error;
    if (byMove) {
        scp = std::make_unique<PacsStorageScp>(m_server.moveAeTitle, m_server.movePort, partial);
        error = scp->openPort();
        if (error.isEmpty()) {
            scp->setOnStored([&](int received) {
                report(received);
                if (wantsStop())
                    scp->refuse();
            });
            scpThread = std::thread([&] { scp->run(); });
        }
    }
    if (error.isEmpty())
        error = a.open(byMove ? PacsAssociation::Purpose::Move : PacsAssociation::Purpose::Get);
    if (error.isEmpty()) {
        DcmDataset keys;
        PacsQueryKeys::retrieveSeries(keys, studyUid, request.seriesUid);
        if (byMove) {
            error = a.move(keys, m_server.moveAeTitle, onResponse);
        } else {
            a.setIncomingFolder(partial, [&](int received) {
                report(received);
                return !wantsStop();
            });
            error = a.get(keys, onResponse);
        }
    }
    if (scp) {
        // The final C-MOVE response may overtake the end of the storage association: give it a moment to close.
        QElapsedTimer waited;
        waited.start();
        while (scp->associationActive() && waited.elapsed() < 5000 && !stop)
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
        scp->requestStop();
        if (scpThread.joinable())
            scpThread.join();
        if (error.isEmpty())
            error = scp->writeError();
    }

    const RetrieveCounts &counts = a.counts();
    result.received = byMove ? (scp ? scp->received() : 0) : a.received();
    if (counts.final && counts.failed + counts.completed + counts.warning > 0)
        result.expected = std::max(counts.completed + counts.failed + counts.warning, result.expected);
    else
        result.expected = std::max(expected.load(), result.expected);
    const QString got = ofExpected(result.received, result.expected);
    const QString server = m_server.displayName();
    if (stop || a.cancelled()) {
        result.cancelled = true;
        result.error = QStringLiteral("retrieve cancelled after %1; nothing was kept").arg(got);
    } else if (!error.isEmpty()) {
        result.error = QStringLiteral("%1; %2 had arrived, nothing was kept").arg(error, got);
    } else if (!counts.final) {
        result.error = QStringLiteral("%1 ended the retrieve without a final response after %2; nothing was kept")
                           .arg(server, got);
    } else if (counts.finalStatus != PacsStatus::kSuccess || counts.failed > 0) {
        result.error
            = QStringLiteral("%1 ended the retrieve with status %2 (%3 failed%4) after %5; nothing was kept")
                  .arg(server, PacsStatus::text(counts.finalStatus))
                  .arg(counts.failed)
                  .arg(counts.errorComment.isEmpty() ? QString() : QStringLiteral(": ") + counts.errorComment, got);
    } else if (result.received == 0 || result.received < result.expected
        || result.received < counts.completed + counts.warning) {
        result.error = QStringLiteral("only %1 arrived from %2; nothing was kept").arg(got, server);
    } else if (result.received != counts.completed + counts.warning) {
        // More than the server sent: something else stored into the C-MOVE port meanwhile.
        result.error = QStringLiteral("%1 instances arrived but %2 sent %3; nothing was kept")
                           .arg(result.received)
                           .arg(server)
                           .arg(counts.completed + counts.warning);
    }

    if (result.error.isEmpty()) {
        a.release();
        if (cache.commit(request.seriesUid, &result.error))
            result.folder = cache.seriesFolder(request.seriesUid);
    } else {
        a.abort();
    }
    if (result.folder.isEmpty())
        cache.discard(request.seriesUid);
    return result;
}

} // namespace palpate
