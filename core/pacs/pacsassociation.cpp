// SPDX-License-Identifier: MIT
#include "core/pacs/pacsassociation.h"

#include "core/pacs/pacsstatus.h"
#include "core/pacs/pacsstoragesopclasses.h"

#include "dcmtk/dcmdata/dctk.h"
#include "dcmtk/oflog/oflog.h"

#include <QDir>

namespace palpate {

namespace {

OFList<OFString> syntaxes(const QStringList &uids)
{
    OFList<OFString> out;
    for (const QString &u : uids)
        out.push_back(OFString(u.toLatin1().constData()));
    return out;
}

QString errorComment(const RetrieveResponse &r)
{
    OFString comment;
    if (r.m_statusDetail && r.m_statusDetail->findAndGetOFString(DCM_ErrorComment, comment).good())
        return QString::fromLatin1(comment.c_str()).trimmed();
    return {};
}

} // namespace

void PacsAssociation::quietDcmtkLog()
{
    // dcmnet's own logger rather than OFLog::configure: the DICOM reader configures the root logger (errors on) when
    // it first decodes a file, which would turn these back on.
    OFLog::getLogger("dcmtk.dcmnet").setLogLevel(OFLogger::FATAL_LOG_LEVEL);
}

PacsAssociation::PacsAssociation(const PacsServer &server) : m_server(server)
{
    quietDcmtkLog();
    setAETitle(server.callingAeTitle.toLatin1().constData());
    setPeerAETitle(server.calledAeTitle.toLatin1().constData());
    setPeerHostName(server.host.toLatin1().constData());
    setPeerPort(Uint16(server.port));
    setConnectionTimeout(kConnectTimeoutSeconds);
    setACSETimeout(kConnectTimeoutSeconds);
    setDIMSEBlockingMode(DIMSE_NONBLOCKING);
    setDIMSETimeout(kDimseTimeoutSeconds);
    setProgressNotificationMode(OFFalse);
}

PacsAssociation::~PacsAssociation()
{
    if (isConnected())
        abort();
}

QString PacsAssociation::describe(const OFCondition &c, const QString &doing) const
{
    const QString where = m_server.name.isEmpty() ? m_server.address()
                                                  : QStringLiteral("%1 (%2)").arg(m_server.name, m_server.address());
    const QString detail = QString::fromLatin1(c.text());
    if (c == DUL_ASSOCIATIONREJECTED)
        return QStringLiteral("%1 refused the association: check the called AE title \"%2\" and that the server "
                              "accepts the calling AE title \"%3\"")
            .arg(where, m_server.calledAeTitle, m_server.callingAeTitle);
    if (c.code() == DULC_TCPINITERROR || detail.contains(u"TCP Initialization Error"))
        return QStringLiteral("cannot connect to %1: %2")
            .arg(where, detail.section(u':', 1).trimmed().isEmpty() ? detail : detail.section(u':', 1).trimmed());
    if (c == DIMSE_NODATAAVAILABLE || detail.contains(u"timeout", Qt::CaseInsensitive))
        return QStringLiteral("%1 stopped answering while %2 (no reply within %3 s)")
            .arg(where, doing)
            .arg(kDimseTimeoutSeconds);
    if (c == DUL_PEERABORTEDASSOCIATION || c == DUL_PEERREQUESTEDRELEASE || c == DUL_NETWORKCLOSED
        || c == DUL_READTIMEOUT || detail.contains(u"closed", Qt::CaseInsensitive))
        return QStringLiteral("the connection to %1 was lost while %2 (%3)").arg(where, doing, detail);
    return QStringLiteral("%1 failed while %2: %3").arg(where, doing, detail);
}

QString PacsAssociation::open(Purpose purpose)
{
    const QStringList uncompressed = PacsStorageSopClasses::uncompressedTransferSyntaxes();
    OFCondition c;
    switch (purpose) {
    case Purpose::Echo:
        c = addPresentationContext(UID_VerificationSOPClass, syntaxes(uncompressed));
        break;
    case Purpose::Find:
        c = addPresentationContext(UID_FINDStudyRootQueryRetrieveInformationModel, syntaxes(uncompressed));
        break;
    case Purpose::Move:
        c = addPresentationContext(UID_FINDStudyRootQueryRetrieveInformationModel, syntaxes(uncompressed));
        if (c.good())
            c = addPresentationContext(UID_MOVEStudyRootQueryRetrieveInformationModel, syntaxes(uncompressed));
        break;
    case Purpose::Get: {
        c = addPresentationContext(UID_FINDStudyRootQueryRetrieveInformationModel, syntaxes(uncompressed));
        if (c.good())
            c = addPresentationContext(UID_GETStudyRootQueryRetrieveInformationModel, syntaxes(uncompressed));
        // C-GET's C-STOREs come back on this association, so Palpate must offer to be their storage SCP.
        const OFList<OFString> storage = syntaxes(PacsStorageSopClasses::acceptedTransferSyntaxes());
        for (const char *sopClass : PacsStorageSopClasses::forGet()) {
            if (c.good())
                c = addPresentationContext(sopClass, storage, ASC_SC_ROLE_SCP);
        }
        break;
    }
    }
    if (c.bad())
        return describe(c, QStringLiteral("preparing the association"));
    c = initNetwork();
    if (c.bad())
        return describe(c, QStringLiteral("setting up the network"));
    c = negotiateAssociation();
    if (c == NET_EC_NoAcceptablePresentationContexts)
        return QStringLiteral("%1 accepted the association but none of the services Palpate asked for")
            .arg(m_server.displayName());
    if (c.bad())
        return describe(c, QStringLiteral("connecting"));
    const char *needed = purpose == Purpose::Echo ? UID_VerificationSOPClass
        : purpose == Purpose::Get                 ? UID_GETStudyRootQueryRetrieveInformationModel
        : purpose == Purpose::Move                ? UID_MOVEStudyRootQueryRetrieveInformationModel
                                                  : UID_FINDStudyRootQueryRetrieveInformationModel;
    if (contextFor(needed) == 0) {
        abort();
        return QStringLiteral("%1 does not offer %2")
            .arg(m_server.displayName(), QString::fromLatin1(dcmFindNameOfUID(needed, needed)));
    }
    return {};
}

T_ASC_PresentationContextID PacsAssociation::contextFor(const char *abstractSyntax) const
{
    return const_cast<PacsAssociation *>(this)->findAnyPresentationContextID(abstractSyntax, "");
}

void PacsAssociation::release()
{
    if (isConnected())
        releaseAssociation();
}

void PacsAssociation::abort()
{
    if (isConnected())
        abortAssociation();
}

QString PacsAssociation::echo()
{
    const OFCondition c = sendECHORequest(contextFor(UID_VerificationSOPClass));
    return c.good() ? QString() : describe(c, QStringLiteral("answering C-ECHO"));
}

QString PacsAssociation::find(DcmDataset &keys, const std::function<bool(DcmDataset &)> &onMatch)
{
    OFList<QRResponse *> responses;
    const OFCondition c
        = sendFINDRequest(contextFor(UID_FINDStudyRootQueryRetrieveInformationModel), &keys, &responses);
    QString error = c.good() ? QString() : describe(c, QStringLiteral("answering the query"));
    bool wanted = true;
    for (QRResponse *r : responses) {
        if (error.isEmpty() && wanted && PacsStatus::isPending(r->m_status) && r->m_dataset)
            wanted = onMatch(*r->m_dataset);
        else if (error.isEmpty() && !PacsStatus::isPending(r->m_status) && r->m_status != PacsStatus::kSuccess) {
            OFString comment;
            if (r->m_statusDetail)
                r->m_statusDetail->findAndGetOFString(DCM_ErrorComment, comment);
            error = QStringLiteral("%1 answered the query with status %2%3")
                        .arg(m_server.displayName(), PacsStatus::text(r->m_status),
                            comment.empty() ? QString() : QStringLiteral(": ") + QString::fromLatin1(comment.c_str()));
        }
        delete r;
    }
    return error;
}

void PacsAssociation::setIncomingFolder(const QString &folder, std::function<bool(int)> onStored)
{
    m_folder = folder;
    m_onStored = std::move(onStored);
}

void PacsAssociation::record(const RetrieveResponse &r)
{
    m_counts.remaining = r.m_numberOfRemainingSubops;
    m_counts.completed = r.m_numberOfCompletedSubops;
    m_counts.failed = r.m_numberOfFailedSubops;
    m_counts.warning = r.m_numberOfWarningSubops;
    if (!PacsStatus::isPending(r.m_status)) {
        m_counts.final = true;
        m_counts.finalStatus = r.m_status;
        m_counts.errorComment = errorComment(r);
        if (m_counts.remaining > 0 && r.m_status == PacsStatus::kSuccess)
            m_counts.remaining = 0;
    }
}

QString PacsAssociation::get(DcmDataset &keys, std::function<bool(const RetrieveCounts &)> onResponse)
{
    m_onResponse = std::move(onResponse);
    m_counts = {};
    const OFCondition c = sendCGETRequest(contextFor(UID_GETStudyRootQueryRetrieveInformationModel), &keys, nullptr);
    if (!m_storeError.isEmpty())
        return m_storeError;
    return c.good() || m_cancelled ? QString() : describe(c, QStringLiteral("sending the series (C-GET)"));
}

QString PacsAssociation::move(
    DcmDataset &keys, const QString &destinationAeTitle, std::function<bool(const RetrieveCounts &)> onResponse)
{
    m_onResponse = std::move(onResponse);
    m_counts = {};
    const OFCondition c = sendMOVERequest(contextFor(UID_MOVEStudyRootQueryRetrieveInformationModel),
        destinationAeTitle.toLatin1().constData(), &keys, nullptr);
    return c.good() || m_cancelled ? QString() : describe(c, QStringLiteral("sending the series (C-MOVE)"));
}

OFCondition PacsAssociation::handleCGETResponse(
    const T_ASC_PresentationContextID presID, RetrieveResponse *response, OFBool &continueCGETSession)
{
    const OFCondition c = DcmSCU::handleCGETResponse(presID, response, continueCGETSession);
    if (response) {
        record(*response);
        if (m_onResponse && !m_onResponse(m_counts)) {
            m_cancelled = true;
            continueCGETSession = OFFalse;
        }
    }
    return c;
}

OFCondition PacsAssociation::handleMOVEResponse(
    const T_ASC_PresentationContextID presID, RetrieveResponse *response, OFBool &waitForNextResponse)
{
    const OFCondition c = DcmSCU::handleMOVEResponse(presID, response, waitForNextResponse);
    if (response) {
        record(*response);
        if (m_onResponse && !m_onResponse(m_counts)) {
            m_cancelled = true;
            waitForNextResponse = OFFalse;
        }
    }
    return c;
}

OFCondition PacsAssociation::handleSTORERequest(const T_ASC_PresentationContextID, DcmDataset *incomingObject,
    OFBool &continueCGETSession, Uint16 &cStoreReturnStatus)
{
    // We own incomingObject (DcmSCU's contract); DcmFileFormat takes it over without a copy.
    if (!incomingObject) {
        cStoreReturnStatus = STATUS_STORE_Error_CannotUnderstand;
        return EC_IllegalParameter;
    }
    if (m_cancelled) {
        delete incomingObject;
        cStoreReturnStatus = STATUS_STORE_Refused_OutOfResources;
        continueCGETSession = OFFalse;
        return EC_Normal;
    }
    const E_TransferSyntax xfer = incomingObject->getOriginalXfer();
    DcmFileFormat file(incomingObject, OFFalse);
    const QString path
        = QDir(m_folder).filePath(QStringLiteral("IM%1.dcm").arg(m_received + 1, 5, 10, QLatin1Char('0')));
    const OFCondition c = file.saveFile(
        OFFilename(QFile::encodeName(path).constData()), xfer == EXS_Unknown ? EXS_LittleEndianExplicit : xfer);
    if (c.bad()) {
        cStoreReturnStatus = STATUS_STORE_Refused_OutOfResources;
        continueCGETSession = OFFalse;
        m_storeError = QStringLiteral("cannot write %1: %2").arg(path, QString::fromLatin1(c.text()));
        return c;
    }
    ++m_received;
    cStoreReturnStatus = STATUS_Success;
    if (m_onStored && !m_onStored(m_received)) {
        m_cancelled = true;
        continueCGETSession = OFFalse;
    }
    return EC_Normal;
}

} // namespace palpate
