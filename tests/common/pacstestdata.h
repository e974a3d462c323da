// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

namespace palpate::test {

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

    // Generates the CT series (instances slices) into folder with Debian's python3 and pydicom running the script
    // (tests pass PALPATE_SOURCE_DIR "/tests/integration/scripts/make_ct_series.py"). Empty on success; otherwise
    // why, with *absent set when python3 or pydicom is not installed (the test skips) rather than failing.
    QString generate(const QString &script, const QString &folder, int instances, bool *absent);
};

} // namespace palpate::test
