// SPDX-License-Identifier: MIT
#include "app/pacsoptions.h"

#include "app/commandline.h"
#include "core/pacs/pacsfindresponse.h"

#include <QCommandLineParser>

namespace palpate {

PacsOptions::PacsOptions()
    : m_echo(QStringLiteral("pacs-echo"), QStringLiteral("C-ECHO a DICOM server; exit 0 when it answers."),
        QStringLiteral("AET@HOST:PORT")),
      m_find(QStringLiteral("pacs-find"),
          QStringLiteral("C-FIND the studies (with their series) matching the filters below."),
          QStringLiteral("AET@HOST:PORT")),
      m_get(QStringLiteral("pacs-get"),
          QStringLiteral(
              "Retrieve the series given by --series (C-GET, or C-MOVE with --move-port) and print its folder."),
          QStringLiteral("AET@HOST:PORT")),
      m_patient(QStringLiteral("patient"), QStringLiteral("With --pacs-find: patient name, wildcards * and ? allowed."),
          QStringLiteral("PATTERN")),
      m_patientId(QStringLiteral("patient-id"), QStringLiteral("With --pacs-find: patient ID."), QStringLiteral("ID")),
      m_studyDate(QStringLiteral("study-date"),
          QStringLiteral("With --pacs-find: study date or range, either end open."),
          QStringLiteral("YYYYMMDD-YYYYMMDD")),
      m_modality(QStringLiteral("modality"), QStringLiteral("With --pacs-find: a modality in the study (CT, MR, ...)."),
          QStringLiteral("MOD")),
      m_accession(
          QStringLiteral("accession"), QStringLiteral("With --pacs-find: accession number."), QStringLiteral("NUMBER")),
      m_out(QStringLiteral("out"),
          QStringLiteral(
              "With --pacs-get: the folder to retrieve into (one sub-folder per series; default: the cache)."),
          QStringLiteral("DIR")),
      m_movePort(QStringLiteral("move-port"),
          QStringLiteral("With --pacs-get: retrieve by C-MOVE into Palpate's storage SCP on this port."),
          QStringLiteral("N")),
      m_moveAet(QStringLiteral("move-aet"),
          QStringLiteral("With --move-port: the AE title the server knows Palpate's storage SCP by (default PALPATE)."),
          QStringLiteral("AET")),
      m_callingAet(QStringLiteral("calling-aet"),
          QStringLiteral("With --pacs-*: Palpate's own AE title (default PALPATE)."), QStringLiteral("AET"))
{
}

void PacsOptions::addTo(QCommandLineParser &p) const
{
    p.addOptions({ m_echo, m_find, m_get, m_patient, m_patientId, m_studyDate, m_modality, m_accession, m_out,
        m_movePort, m_moveAet, m_callingAet });
}

bool PacsOptions::anySet(const QCommandLineParser &p) const
{
    for (const QCommandLineOption *o : { &m_echo, &m_find, &m_get, &m_patient, &m_patientId, &m_studyDate, &m_modality,
             &m_accession, &m_out, &m_movePort, &m_moveAet, &m_callingAet }) {
        if (p.isSet(*o))
            return true;
    }
    return false;
}

QString PacsOptions::apply(const QCommandLineParser &p, CommandLine &cl) const
{
    const int modes = int(p.isSet(m_echo)) + int(p.isSet(m_find)) + int(p.isSet(m_get));
    if (modes == 0)
        return QStringLiteral(
            "--patient, --out, --move-port and the other PACS options need --pacs-echo, --pacs-find or --pacs-get");
    if (modes > 1)
        return QStringLiteral("--pacs-echo, --pacs-find and --pacs-get cannot be combined");
    if (!cl.input.isEmpty())
        return QStringLiteral("the PACS commands take no FILE (got \"%1\")").arg(cl.input);
    const QCommandLineOption &mode = p.isSet(m_echo) ? m_echo : p.isSet(m_find) ? m_find : m_get;
    cl.mode = p.isSet(m_echo) ? CommandLine::Mode::PacsEcho
        : p.isSet(m_find)     ? CommandLine::Mode::PacsFind
                              : CommandLine::Mode::PacsGet;
    QString error;
    const std::optional<PacsServer> server = PacsServer::fromAddress(p.value(mode), &error);
    if (!server)
        return error;
    PacsCommandLine &pacs = cl.pacs;
    pacs.server = *server;
    if (p.isSet(m_callingAet))
        pacs.server.callingAeTitle = p.value(m_callingAet);
    if (!PacsServer::isValidAeTitle(pacs.server.callingAeTitle))
        return QStringLiteral("--calling-aet must be 1 to 16 printable ASCII characters");

    const bool findOnly = p.isSet(m_patient) || p.isSet(m_patientId) || p.isSet(m_studyDate) || p.isSet(m_modality)
        || p.isSet(m_accession);
    if (findOnly && cl.mode != CommandLine::Mode::PacsFind)
        return QStringLiteral("--patient, --patient-id, --study-date, --modality and --accession go with --pacs-find");
    const bool getOnly = p.isSet(m_out) || p.isSet(m_movePort) || p.isSet(m_moveAet);
    if (getOnly && cl.mode != CommandLine::Mode::PacsGet)
        return QStringLiteral("--out, --move-port and --move-aet go with --pacs-get");
    if (cl.json && cl.mode != CommandLine::Mode::PacsFind)
        return QStringLiteral("--json goes with --pacs-find or --info");
    if (!cl.load.seriesId.isEmpty() && cl.mode != CommandLine::Mode::PacsGet)
        return QStringLiteral("--series goes with --pacs-get here");

    pacs.query.patientName = p.value(m_patient);
    pacs.query.patientId = p.value(m_patientId);
    pacs.query.modality = p.value(m_modality);
    pacs.query.accessionNumber = p.value(m_accession);
    if (p.isSet(m_studyDate) && !pacs.query.setStudyDateRange(p.value(m_studyDate)))
        return QStringLiteral("--study-date expects YYYYMMDD, YYYYMMDD-YYYYMMDD, YYYYMMDD- or -YYYYMMDD, got \"%1\"")
            .arg(p.value(m_studyDate));
    if (QString why = pacs.query.validationError(); !why.isEmpty())
        return why;

    if (cl.mode == CommandLine::Mode::PacsGet) {
        if (cl.load.seriesId.isEmpty())
            return QStringLiteral("--pacs-get needs --series UID");
        if (!PacsFindResponse::isValidUid(cl.load.seriesId))
            return QStringLiteral("--series: \"%1\" is not a DICOM UID").arg(cl.load.seriesId);
        pacs.outDir = p.value(m_out);
        if (p.isSet(m_moveAet) && !p.isSet(m_movePort))
            return QStringLiteral("--move-aet needs --move-port");
        if (p.isSet(m_movePort)) {
            bool ok = false;
            pacs.server.movePort = p.value(m_movePort).toInt(&ok);
            if (!ok || pacs.server.movePort < 1 || pacs.server.movePort > 65535)
                return QStringLiteral("--move-port must be a number from 1 to 65535");
            pacs.server.retrieveMethod = PacsServer::RetrieveMethod::Move;
            if (p.isSet(m_moveAet))
                pacs.server.moveAeTitle = p.value(m_moveAet);
            if (!PacsServer::isValidAeTitle(pacs.server.moveAeTitle))
                return QStringLiteral("--move-aet must be 1 to 16 printable ASCII characters");
        }
    }
    return {};
}

} // namespace palpate
