// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

namespace palpate {

// One loadable series found by scanDicom(): a SeriesInstanceUID, split further by image size and orientation
// (a localizer and the axial stack often share one UID). `id` is what LoadOptions::seriesId takes.
struct DicomSeriesInfo
{
    QString id;
    QString seriesInstanceUid;
    QString patientName;
    QString patientId;
    QString studyDate;
    QString studyDescription;
    QString seriesDescription;
    QString modality;
    int seriesNumber = 0;
    int rows = 0;
    int columns = 0;
    int sliceCount = 0; // images (frames of a multi-frame file count one each)
    QStringList files; // in scan order; the reader sorts them geometrically
};

} // namespace palpate
