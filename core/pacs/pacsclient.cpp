// SPDX-License-Identifier: MIT
#include "core/pacs/pacsclient.h"

#include "core/pacs/pacsassociation.h"
#include "core/pacs/pacsfindresponse.h"
#include "core/pacs/pacsquerykeys.h"

#include "dcmtk/dcmdata/dctk.h"

#include <algorithm>

namespace palpate {

QString PacsClient::echo() const
{
    PacsAssociation a(m_server);
    if (QString error = a.open(PacsAssociation::Purpose::Echo); !error.isEmpty())
        return error;
    const QString error = a.echo();
    if (error.isEmpty())
        a.release();
    return error;
}

PacsFindResult PacsClient::findStudies(const PacsQuery &query) const
{
    PacsFindResult result;
    if (QString why = query.validationError(); !why.isEmpty()) {
        result.error = why;
        return result;
    }
    PacsAssociation a(m_server);
    result.error = a.open(PacsAssociation::Purpose::Find);
    if (!result.error.isEmpty())
        return result;

    DcmDataset studyKeys;
    PacsQueryKeys::study(studyKeys, query);
    result.error = a.find(studyKeys, [&](DcmDataset &identifier) {
        QString why;
        if (std::optional<PacsStudy> s = PacsFindResponse::study(identifier, &why))
            result.studies.append(std::move(*s));
        else
            result.warnings.append(why);
        if (result.studies.size() < kMaxStudies)
            return true;
        result.warnings.append(QStringLiteral("more than %1 studies match: showing the first %1").arg(kMaxStudies));
        return false;
    });
    for (PacsStudy &study : result.studies) {
        if (!result.error.isEmpty())
            break;
        DcmDataset seriesKeys;
        PacsQueryKeys::series(seriesKeys, study.studyUid);
        result.error = a.find(seriesKeys, [&](DcmDataset &identifier) {
            QString why;
            if (std::optional<PacsSeries> s = PacsFindResponse::series(identifier, &why))
                study.series.append(std::move(*s));
            else
                result.warnings.append(why);
            return true;
        });
        std::stable_sort(study.series.begin(), study.series.end(),
            [](const PacsSeries &x, const PacsSeries &y) { return x.seriesNumber.toInt() < y.seriesNumber.toInt(); });
    }
    if (result.error.isEmpty())
        a.release();
    else
        a.abort();
    if (!result.error.isEmpty())
        result.studies.clear(); // a half-answered query is not shown as if it were the answer
    return result;
}

PacsSeriesLookup PacsClient::lookupSeries(const QString &seriesUid) const
{
    PacsSeriesLookup result;
    if (!PacsFindResponse::isValidUid(seriesUid)) {
        result.error = QStringLiteral("\"%1\" is not a DICOM UID").arg(seriesUid);
        return result;
    }
    PacsAssociation a(m_server);
    result.error = a.open(PacsAssociation::Purpose::Find);
    if (!result.error.isEmpty())
        return result;
    DcmDataset keys;
    PacsQueryKeys::series(keys, QString(), seriesUid);
    bool found = false;
    result.error = a.find(keys, [&](DcmDataset &identifier) {
        OFString study;
        identifier.findAndGetOFString(DCM_StudyInstanceUID, study);
        std::optional<PacsSeries> s = PacsFindResponse::series(identifier);
        if (s && s->seriesUid == seriesUid
            && PacsFindResponse::isValidUid(QString::fromLatin1(study.c_str()).trimmed())) {
            result.series = *s;
            result.studyUid = QString::fromLatin1(study.c_str()).trimmed();
            found = true;
        }
        return !found;
    });
    if (result.error.isEmpty())
        a.release();
    else
        a.abort();
    if (result.error.isEmpty() && !found)
        result.error = QStringLiteral("%1 has no series %2").arg(m_server.displayName(), seriesUid);
    return result;
}

} // namespace palpate
