// SPDX-License-Identifier: MIT
#pragma once

// Internal to core/pacs: Palpate's storage SCP, the C-MOVE destination.
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "dcmtk/dcmnet/dstorscp.h"

#include <QString>

#include <atomic>
#include <functional>

namespace palpate {

// DCMTK's storage SCP, listening on one port for the server's C-STORE sub-operations of a C-MOVE. Files are named
// IM00001.dcm, ... in the folder (never after the sender's UIDs). The listen loop runs on its own thread and
// returns within a second of requestStop(); once refuse() is called every further instance is refused without
// being written, which makes the server end its C-MOVE at once (a cancel).
class PacsStorageScp : public DcmStorageSCP
{
public:
    PacsStorageScp(const QString &aeTitle, int port, const QString &folder);

    // Binds the port; empty on success, else why not (in use, not permitted). Call before the C-MOVE is sent.
    QString openPort();
    void run(); // accepts associations until requestStop()
    void requestStop() { m_stop = true; }
    void refuse() { m_refuse = true; }

    int received() const { return m_received; }
    bool associationActive() const { return m_inAssociation; }
    QString writeError() const;

    // Called on the SCP's thread after each stored instance.
    void setOnStored(std::function<void(int received)> onStored) { m_onStored = std::move(onStored); }

protected:
    OFBool checkCalledAETitleAccepted(const OFString &calledAE) override;
    Uint16 checkAndProcessSTORERequest(const T_DIMSE_C_StoreRQ &reqMessage, DcmFileFormat &fileformat) override;
    OFCondition generateSTORERequestFilename(const T_DIMSE_C_StoreRQ &reqMessage, OFString &filename) override;
    void notifyAssociationAcknowledge() override;
    void notifyAssociationTermination() override;
    OFBool stopAfterConnectionTimeout() override { return m_stop; }
    OFBool stopAfterCurrentAssociation() override { return m_stop; }

private:
    QString m_aeTitle;
    int m_port;
    QString m_folder;
    std::function<void(int)> m_onStored;
    std::atomic<bool> m_stop { false };
    std::atomic<bool> m_refuse { false };
    std::atomic<bool> m_inAssociation { false };
    std::atomic<int> m_received { 0 };
    int m_named = 0;
    QString m_writeError;
};

} // namespace palpate
