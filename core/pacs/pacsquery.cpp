// SPDX-License-Identifier: MIT
#include "core/pacs/pacsquery.h"

#include <QDate>
#include <QRegularExpression>

namespace palpate {

namespace {

bool isDate(const QString &s)
{
    return s.isEmpty() || QDate::fromString(s, QStringLiteral("yyyyMMdd")).isValid();
}

} // namespace

QString PacsQuery::studyDateRange() const
{
    if (studyDateFrom.isEmpty() && studyDateTo.isEmpty())
        return {};
    if (studyDateFrom == studyDateTo)
        return studyDateFrom;
    return studyDateFrom + QLatin1Char('-') + studyDateTo;
}

bool PacsQuery::setStudyDateRange(const QString &range)
{
    static const QRegularExpression form(QStringLiteral("^(\\d{8})?(-)?(\\d{8})?$"));
    const QRegularExpressionMatch m = form.match(range);
    if (range.isEmpty() || !m.hasMatch())
        return false;
    const QString from = m.captured(1), to = m.captured(3);
    if (!isDate(from) || !isDate(to) || (from.isEmpty() && to.isEmpty()))
        return false;
    studyDateFrom = from;
    studyDateTo = m.captured(2).isEmpty() ? from : to;
    return true;
}

QString PacsQuery::validationError() const
{
    if (!isDate(studyDateFrom) || !isDate(studyDateTo))
        return QStringLiteral("study dates must be valid dates written YYYYMMDD");
    if (!studyDateFrom.isEmpty() && !studyDateTo.isEmpty() && studyDateFrom > studyDateTo)
        return QStringLiteral("the study date range ends before it starts");
    // A backslash separates values in DICOM: a key with one would be sent as several keys.
    for (const QString *key : { &patientName, &patientId, &modality, &accessionNumber }) {
        if (key->contains(u'\\'))
            return QStringLiteral("a search field may not contain a backslash");
    }
    return {};
}

} // namespace palpate
