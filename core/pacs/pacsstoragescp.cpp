// SPDX-License-Identifier: MIT
#include "core/pacs/pacsstoragescp.h"

#include "core/pacs/pacsassociation.h"
#include "core/pacs/pacsstoragesopclasses.h"

#include "dcmtk/dcmdata/dctk.h"

#include <QDir>

namespace palpate {

PacsStorageScp::PacsStorageScp(const QString &aeTitle, int port, const QString &folder)
    : m_aeTitle(aeTitle), m_port(port), m_folder(folder)
{
    PacsAssociation::quietDcmtkLog();
    setAETitle(aeTitle.toLatin1().constData());
    setPort(Uint16(port));
    setOutputDirectory(QFile::encodeName(folder).constData());
    setDirectoryGenerationMode(DGM_NoSubdirectory);
    setDatasetStorageMode(DGM_StoreToFile);
    // Non-blocking accept with a 1 s timeout: the listen loop looks at requestStop() once a second.
    setConnectionBlockingMode(DUL_NOBLOCK);
    setConnectionTimeout(1);
    setDIMSEBlockingMode(DIMSE_NONBLOCKING);
    setDIMSETimeout(30);
    setACSETimeout(5);
    setHostLookupEnabled(OFFalse);
    OFList<OFString> syntaxes;
    for (const QString &u : PacsStorageSopClasses::acceptedTransferSyntaxes())
        syntaxes.push_back(OFString(u.toLatin1().constData()));
    // DcmStorageSCP offers Verification itself; an abstract syntax twice would make the profile invalid.
    for (const char *sopClass : PacsStorageSopClasses::forMove())
        addPresentationContext(sopClass, syntaxes);
}

QString PacsStorageScp::openPort()
{
    const OFCondition c = openListenPort();
    if (c.good())
        return {};
    const QString detail = QString::fromLatin1(c.text());
    if (c == NET_EC_InsufficientPortPrivileges)
        return QStringLiteral("Palpate may not listen on port %1 for C-MOVE (ports below 1024 need privileges)")
            .arg(m_port);
    return QStringLiteral("Palpate cannot listen on port %1 for C-MOVE; is another program using it? (%2)")
        .arg(m_port)
        .arg(detail);
}

void PacsStorageScp::run()
{
    acceptAssociations();
}

QString PacsStorageScp::writeError() const
{
    return m_writeError;
}

OFBool PacsStorageScp::checkCalledAETitleAccepted(const OFString &calledAE)
{
    return QString::fromLatin1(calledAE.c_str()).trimmed() == m_aeTitle;
}

Uint16 PacsStorageScp::checkAndProcessSTORERequest(const T_DIMSE_C_StoreRQ &reqMessage, DcmFileFormat &fileformat)
{
    if (m_refuse || m_stop)
        return STATUS_STORE_Refused_OutOfResources;
    // Written here rather than by DcmStorageSCP, whose file names come from the sender's UIDs.
    OFString filename;
    generateSTORERequestFilename(reqMessage, filename);
    DcmDataset *ds = fileformat.getDataset();
    const E_TransferSyntax xfer = ds ? ds->getOriginalXfer() : EXS_Unknown;
    const OFCondition c
        = fileformat.saveFile(OFFilename(filename), xfer == EXS_Unknown ? EXS_LittleEndianExplicit : xfer);
    if (c.bad()) {
        if (m_writeError.isEmpty())
            m_writeError = QStringLiteral("cannot write %1: %2")
                               .arg(QFile::decodeName(filename.c_str()), QString::fromLatin1(c.text()));
        return STATUS_STORE_Refused_OutOfResources;
    }
    const int n = ++m_received;
    if (m_onStored)
        m_onStored(n);
    return STATUS_Success;
}

OFCondition PacsStorageScp::generateSTORERequestFilename(const T_DIMSE_C_StoreRQ &, OFString &filename)
{
    ++m_named;
    const QString path = QDir(m_folder).filePath(QStringLiteral("IM%1.dcm").arg(m_named, 5, 10, QLatin1Char('0')));
    filename = QFile::encodeName(path).constData();
    return EC_Normal;
}

void PacsStorageScp::notifyAssociationAcknowledge()
{
    m_inAssociation = true;
}

void PacsStorageScp::notifyAssociationTermination()
{
    m_inAssociation = false;
}

} // namespace palpate
