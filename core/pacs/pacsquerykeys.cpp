// SPDX-License-Identifier: MIT
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/pacs/pacsquerykeys.h"

#include "dcmtk/dcmdata/dctk.h"

namespace palpate::PacsQueryKeys {

namespace {

void put(DcmDataset &keys, const DcmTagKey &tag, const QString &value)
{
    keys.putAndInsertString(tag, value.toUtf8().constData());
}

} // namespace

void study(DcmDataset &keys, const PacsQuery &q)
{
    put(keys, DCM_SpecificCharacterSet, QStringLiteral("ISO_IR 192"));
    put(keys, DCM_QueryRetrieveLevel, QStringLiteral("STUDY"));
    put(keys, DCM_StudyInstanceUID, {});
    put(keys, DCM_PatientName, q.patientName);
    put(keys, DCM_PatientID, q.patientId);
    put(keys, DCM_StudyDate, q.studyDateRange());
    put(keys, DCM_StudyTime, {});
    put(keys, DCM_StudyDescription, {});
    put(keys, DCM_AccessionNumber, q.accessionNumber);
    put(keys, DCM_ModalitiesInStudy, q.modality.trimmed().toUpper());
}

void series(DcmDataset &keys, const QString &studyUid, const QString &seriesUid)
{
    put(keys, DCM_SpecificCharacterSet, QStringLiteral("ISO_IR 192"));
    put(keys, DCM_QueryRetrieveLevel, QStringLiteral("SERIES"));
    put(keys, DCM_StudyInstanceUID, studyUid);
    put(keys, DCM_SeriesInstanceUID, seriesUid);
    put(keys, DCM_Modality, {});
    put(keys, DCM_SeriesDescription, {});
    put(keys, DCM_SeriesNumber, {});
    put(keys, DCM_NumberOfSeriesRelatedInstances, {});
}

void retrieveSeries(DcmDataset &keys, const QString &studyUid, const QString &seriesUid)
{
    put(keys, DCM_QueryRetrieveLevel, QStringLiteral("SERIES"));
    put(keys, DCM_StudyInstanceUID, studyUid);
    put(keys, DCM_SeriesInstanceUID, seriesUid);
}

} // namespace palpate::PacsQueryKeys
