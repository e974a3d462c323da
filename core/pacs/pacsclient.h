// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsquery.h"
#include "core/pacs/pacsserver.h"
#include "core/pacs/pacsstudy.h"

#include <QStringList>

namespace palpate {

struct PacsFindResult
{
    QList<PacsStudy> studies; // each with its series
    QString error; // empty on success: a sentence naming the server and what went wrong
    QStringList warnings; // responses that were dropped, and why
    bool ok() const { return error.isEmpty(); }
};

// The series a UID names, with the study it belongs to (a C-MOVE or C-GET at SERIES level needs both).
struct PacsSeriesLookup
{
    QString studyUid;
    PacsSeries series;
    QString error;
    bool ok() const { return error.isEmpty(); }
};

// C-ECHO and C-FIND against one server, each on its own association. Blocking: call it off the GUI thread.
// A host that does not answer fails within PacsAssociation::kConnectTimeoutSeconds.
class PacsClient
{
public:
    explicit PacsClient(PacsServer server) : m_server(std::move(server)) { }

    QString echo() const; // empty when the server answered
    // Study-root C-FIND at STUDY level, then at SERIES level for each study found, on one association.
    PacsFindResult findStudies(const PacsQuery &query) const;
    PacsSeriesLookup lookupSeries(const QString &seriesUid) const;

    static constexpr int kMaxStudies = 1000; // more matches than this: refine the query (said in a warning)

private:
    PacsServer m_server;
};

} // namespace palpate
