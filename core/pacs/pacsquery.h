// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

namespace palpate {

// What the user filters a study-root C-FIND by. Empty fields match everything; patientName may hold DICOM
// wildcards (* and ?); dates are YYYYMMDD, either end of the range may be open.
struct PacsQuery
{
    QString patientName;
    QString patientId;
    QString studyDateFrom;
    QString studyDateTo;
    QString modality;
    QString accessionNumber;

    // The StudyDate matching key: "", "A", "A-", "-B" or "A-B".
    QString studyDateRange() const;
    // Parses "YYYYMMDD-YYYYMMDD" (either side may be empty, or one date alone); false on anything else.
    bool setStudyDateRange(const QString &range);
    // Empty when the keys can be sent; otherwise why not (a malformed date, a backslash that would split a key).
    QString validationError() const;
};

} // namespace palpate
