// SPDX-License-Identifier: MIT
#pragma once

#include <QList>
#include <QString>

namespace palpate {

// One series as a SERIES-level C-FIND response describes it. instances is -1 when the server did not say.
struct PacsSeries
{
    QString seriesUid;
    QString modality;
    QString seriesDescription;
    QString seriesNumber;
    int instances = -1;

    bool operator==(const PacsSeries &) const = default;
};

// One study as a STUDY-level C-FIND response describes it, with the series found under it.
struct PacsStudy
{
    QString studyUid;
    QString patientName;
    QString patientId;
    QString studyDate; // YYYYMMDD as the server sent it
    QString studyTime;
    QString studyDescription;
    QString accessionNumber;
    QString modalitiesInStudy; // "CT\MR" joined with ", "
    QList<PacsSeries> series;

    bool operator==(const PacsStudy &) const = default;
};

} // namespace palpate
