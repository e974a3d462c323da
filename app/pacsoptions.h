// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsquery.h"
#include "core/pacs/pacsserver.h"

#include <QCommandLineOption>

class QCommandLineParser;

namespace palpate {

struct CommandLine;

// What --pacs-echo / --pacs-find / --pacs-get asked for (the series UID comes from --series, --json is shared).
struct PacsCommandLine
{
    PacsServer server;
    PacsQuery query;
    QString outDir; // --out; empty: the cache
};

// The PACS options of the command line, registered on the one parser so that every option is known to it.
class PacsOptions
{
public:
    PacsOptions();
    void addTo(QCommandLineParser &parser) const;
    bool anySet(const QCommandLineParser &parser) const; // any PACS mode or PACS-only option
    // Sets cl.mode and cl.pacs; returns an error sentence for bad arguments (exit 2), empty when they are fine.
    QString apply(const QCommandLineParser &parser, CommandLine &cl) const;

private:
    QCommandLineOption m_echo, m_find, m_get, m_patient, m_patientId, m_studyDate, m_modality, m_accession, m_out,
        m_movePort, m_moveAet, m_callingAet;
};

} // namespace palpate
