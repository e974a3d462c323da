// SPDX-License-Identifier: MIT
// --pacs-echo, --pacs-find, --pacs-get: the PACS client without a window, for scripts (exit 0 success, 1 network or
// server failure with the reason on stderr; bad arguments exit 2 before this runs).
#include "app/headlesscommands.h"

#include "core/pacs/pacsclient.h"
#include "core/pacs/pacsretriever.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cstdio>

#include <unistd.h>

namespace palpate {

namespace {

QJsonArray studiesJson(const QList<PacsStudy> &studies)
{
    QJsonArray out;
    for (const PacsStudy &s : studies) {
        QJsonArray series;
        for (const PacsSeries &r : s.series) {
            series.append(QJsonObject { { QStringLiteral("series_uid"), r.seriesUid },
                { QStringLiteral("modality"), r.modality },
                { QStringLiteral("series_description"), r.seriesDescription },
                { QStringLiteral("series_number"), r.seriesNumber }, { QStringLiteral("instances"), r.instances } });
        }
        out.append(QJsonObject { { QStringLiteral("patient_name"), s.patientName },
            { QStringLiteral("patient_id"), s.patientId }, { QStringLiteral("study_uid"), s.studyUid },
            { QStringLiteral("study_date"), s.studyDate }, { QStringLiteral("study_description"), s.studyDescription },
            { QStringLiteral("accession_number"), s.accessionNumber }, { QStringLiteral("series"), series } });
    }
    return out;
}

QString studiesText(const QList<PacsStudy> &studies)
{
    QString out;
    for (const PacsStudy &s : studies) {
        out += QStringLiteral("%1  %2  %3  %4  %5\n")
                   .arg(s.studyDate, s.patientName, s.patientId, s.studyDescription, s.studyUid);
        for (const PacsSeries &r : s.series) {
            out += QStringLiteral("    %1  %2  %3 instances  %4  %5\n")
                       .arg(r.modality, r.seriesNumber,
                           r.instances >= 0 ? QString::number(r.instances) : QStringLiteral("?"), r.seriesDescription,
                           r.seriesUid);
        }
    }
    return out;
}

int fail(const QString &why)
{
    std::fprintf(stderr, "palpate: %s\n", qPrintable(why));
    return 1;
}

} // namespace

int runPacsCommand(const CommandLine &cl)
{
    // The same cache folder as the window's (QStandardPaths uses these names).
    QCoreApplication::setApplicationName(QStringLiteral("Palpate"));
    QCoreApplication::setOrganizationName(QStringLiteral("Palpate"));
    const PacsServer &server = cl.pacs.server;
    switch (cl.mode) {
    case CommandLine::Mode::PacsEcho: {
        if (const QString error = PacsClient(server).echo(); !error.isEmpty())
            return fail(error);
        std::printf("%s answered C-ECHO\n", qPrintable(server.address()));
        return 0;
    }
    case CommandLine::Mode::PacsFind: {
        const PacsFindResult r = PacsClient(server).findStudies(cl.pacs.query);
        for (const QString &w : r.warnings)
            std::fprintf(stderr, "palpate: warning: %s\n", qPrintable(w));
        if (!r.ok())
            return fail(r.error);
        if (cl.json) {
            const QByteArray out = QJsonDocument(studiesJson(r.studies)).toJson(QJsonDocument::Indented);
            std::fwrite(out.constData(), 1, std::size_t(out.size()), stdout);
        } else if (r.studies.isEmpty()) {
            std::printf("no studies match\n");
        } else {
            std::fputs(qPrintable(studiesText(r.studies)), stdout);
        }
        return 0;
    }
    case CommandLine::Mode::PacsGet: {
        PacsRetrieveRequest request;
        request.seriesUid = cl.load.seriesId;
        request.cacheRoot = cl.pacs.outDir;
        // Progress on a terminal only: a script reading stderr gets the outcome, not a line per instance.
        const bool tty = ::isatty(STDERR_FILENO) == 1;
        PacsRetriever::Progress progress;
        if (tty) {
            progress = [](int received, int expected) {
                std::fprintf(stderr, "\rreceived %d of %s instances", received,
                    expected >= 0 ? qPrintable(QString::number(expected)) : "?");
            };
        }
        const PacsRetrieveResult r = PacsRetriever(server).retrieveSeries(request, progress);
        if (tty)
            std::fputc('\n', stderr);
        if (!r.ok())
            return fail(r.error);
        std::printf("%s\n", qPrintable(r.folder));
        return 0;
    }
    default:
        return 2;
    }
}

} // namespace palpate
