// SPDX-License-Identifier: MIT
#pragma once

// Internal to core/pacs: the one place that speaks DCMTK's DcmSCU. PacsClient and PacsRetriever use it.
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/pacs/pacsserver.h"

#include "dcmtk/dcmnet/scu.h"

#include <QString>

#include <cstdint>
#include <functional>

namespace palpate {

// What the C-GET / C-MOVE responses said so far: the server's own count of the sub-operations.
struct RetrieveCounts
{
    int remaining = -1;
    int completed = 0;
    int failed = 0;
    int warning = 0;
    bool final = false;
    std::uint16_t finalStatus = 0;
    QString errorComment;
    int total() const { return remaining < 0 ? -1 : remaining + completed + failed + warning; }
};

// One association with a DICOM server: ECHO, study-root FIND, GET (with storage presentation contexts in the SCP
// role, so the instances come back on the same association) or MOVE. Every call returns an empty string on
// success and otherwise what went wrong, in words that name the server.
class PacsAssociation : public DcmSCU
{
public:
    enum class Purpose { Echo, Find, Get, Move };

    // Connect and association timeouts: a host that does not answer is reported within this (the Test button
    // promises an answer within 5 s), not after TCP's minutes.
    static constexpr int kConnectTimeoutSeconds = 4;
    // A server silent this long in the middle of a query or transfer has gone away.
    static constexpr int kDimseTimeoutSeconds = 30;

    explicit PacsAssociation(const PacsServer &server);
    ~PacsAssociation() override;

    QString open(Purpose purpose);
    void release(); // graceful; after an error or a cancel use abort()
    void abort();

    QString echo();
    // Sends `keys` and hands each matching identifier to onMatch (return false to stop).
    QString find(DcmDataset &keys, const std::function<bool(DcmDataset &)> &onMatch);

    // Retrieve. Instances that arrive by C-GET are written into `folder` as IM00001.dcm, ... (never named by the
    // server's UIDs); onStored is told how many have arrived and returns false to cancel.
    void setIncomingFolder(const QString &folder, std::function<bool(int received)> onStored);
    // onResponse is told the server's counts after each response and returns false to cancel.
    QString get(DcmDataset &keys, std::function<bool(const RetrieveCounts &)> onResponse);
    QString move(
        DcmDataset &keys, const QString &destinationAeTitle, std::function<bool(const RetrieveCounts &)> onResponse);
    const RetrieveCounts &counts() const { return m_counts; }
    int received() const { return m_received; }
    bool cancelled() const { return m_cancelled; }

    QString describe(const OFCondition &c, const QString &doing) const;
    // DcmSCU/DcmSCP log every refused association and dropped connection on stderr; Palpate reports them itself,
    // in words, where the user sees them.
    static void quietDcmtkLog();

protected:
    OFCondition handleCGETResponse(
        const T_ASC_PresentationContextID presID, RetrieveResponse *response, OFBool &continueCGETSession) override;
    OFCondition handleSTORERequest(const T_ASC_PresentationContextID presID, DcmDataset *incomingObject,
        OFBool &continueCGETSession, Uint16 &cStoreReturnStatus) override;
    OFCondition handleMOVEResponse(
        const T_ASC_PresentationContextID presID, RetrieveResponse *response, OFBool &waitForNextResponse) override;

private:
    void record(const RetrieveResponse &response);
    T_ASC_PresentationContextID contextFor(const char *abstractSyntax) const;

    PacsServer m_server;
    QString m_folder;
    std::function<bool(int)> m_onStored;
    std::function<bool(const RetrieveCounts &)> m_onResponse;
    RetrieveCounts m_counts;
    int m_received = 0;
    bool m_cancelled = false;
    QString m_storeError;
};

} // namespace palpate
