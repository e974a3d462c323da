// SPDX-License-Identifier: MIT
#pragma once

#include "common/ioclinicalreference.h"

#include <QString>
#include <QStringList>

namespace palpate::test {

class OrthancServer;

// What the PACS tests put on their Orthanc: a generated multi-slice CT series (tests/integration/scripts/
// make_ct_series.py, "Palpate^Phantom", 20260315) and three of pydicom's test files (CT_small: CompressedSamples^CT1,
// 20040119; MR_small: CompressedSamples^MR1, 20040826; rtdose: Lastname^Firstname, RTDOSE 20030805).
struct PacsTestData
{
    QString ctFolder;
    QString ctStudyUid;
    QString ctSeriesUid;
    int ctInstances = 0;

    static constexpr const char *kMrSeriesUid = "1.3.6.1.4.1.5962.1.3.4.1.20040826185059.5457";
    static QStringList pydicomFiles(); // CT_small.dcm, MR_small.dcm, rtdose.dcm

    // Generates the CT series (instances slices) into folder with the script (tests pass PALPATE_SOURCE_DIR
    // "/tests/integration/scripts/make_ct_series.py"). The outcome follows ReferenceRun: absent when python3-pydicom
    // is missing (skip), failed otherwise.
    ReferenceRun generate(const QString &script, const QString &folder, int instances);
};

} // namespace palpate::test
