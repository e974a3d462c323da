// SPDX-License-Identifier: MIT
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/pacs/pacsfindresponse.h"

#include "dcmtk/dcmdata/dctk.h"

#include <QStringList>

namespace palpate {

namespace {

// One attribute as display text: all values (joined with ", "), decoded, trimmed and cut to kMaxTextLength.
QString text(DcmDataset &ds, const DcmTagKey &tag, bool utf8)
{
    OFString value;
    if (ds.findAndGetOFStringArray(tag, value).bad())
        return {};
    const QByteArray raw(value.c_str(), qsizetype(value.length()));
    QString s = utf8 ? QString::fromUtf8(raw) : QString::fromLatin1(raw);
    s.replace(u'\\', QStringLiteral(", "));
    for (QChar &c : s) {
        if (c.unicode() < 0x20)
            c = u' ';
    }
    s = s.trimmed();
    if (s.size() > PacsFindResponse::kMaxTextLength)
        s = s.left(PacsFindResponse::kMaxTextLength - 1) + QChar(0x2026);
    return s;
}

// Converts the identifier to UTF-8 once; true when its text is UTF-8 afterwards. Plain ASCII (no Specific Character
// Set) is UTF-8 already; a character set DCMTK cannot convert falls back to Latin-1, which never fails to decode.
bool toUtf8(DcmDataset &ds)
{
    OFString charset;
    if (ds.findAndGetOFStringArray(DCM_SpecificCharacterSet, charset).bad() || charset.empty() || charset == "ISO_IR 6"
        || charset == "ISO_IR 192")
        return true;
    return ds.convertToUTF8().good();
}

QString uid(DcmDataset &ds, const DcmTagKey &tag)
{
    OFString value;
    if (ds.findAndGetOFString(tag, value).bad())
        return {};
    // UIDs are padded with a NUL to even length; a lenient server may pad with a space.
    return QString::fromLatin1(value.c_str()).trimmed();
}

template<typename T> std::optional<T> drop(QString *why, const QString &reason)
{
    if (why)
        *why = reason;
    return std::nullopt;
}

} // namespace

bool PacsFindResponse::isValidUid(const QString &uid)
{
    if (uid.isEmpty() || uid.size() > 64 || uid.startsWith(u'.') || uid.endsWith(u'.')
        || uid.contains(QStringLiteral("..")))
        return false;
    for (QChar c : uid) {
        if (!(c.isDigit() && c.unicode() < 0x80) && c != u'.')
            return false;
    }
    return true;
}

std::optional<PacsStudy> PacsFindResponse::study(DcmDataset &ds, QString *why)
{
    PacsStudy s;
    s.studyUid = uid(ds, DCM_StudyInstanceUID);
    if (!isValidUid(s.studyUid))
        return drop<PacsStudy>(why, QStringLiteral("a study response without a valid Study Instance UID"));
    const bool utf8 = toUtf8(ds);
    s.patientName = text(ds, DCM_PatientName, utf8);
    s.patientId = text(ds, DCM_PatientID, utf8);
    s.studyDate = text(ds, DCM_StudyDate, utf8);
    s.studyTime = text(ds, DCM_StudyTime, utf8);
    s.studyDescription = text(ds, DCM_StudyDescription, utf8);
    s.accessionNumber = text(ds, DCM_AccessionNumber, utf8);
    s.modalitiesInStudy = text(ds, DCM_ModalitiesInStudy, utf8);
    return s;
}

std::optional<PacsSeries> PacsFindResponse::series(DcmDataset &ds, QString *why)
{
    PacsSeries s;
    s.seriesUid = uid(ds, DCM_SeriesInstanceUID);
    if (!isValidUid(s.seriesUid))
        return drop<PacsSeries>(why, QStringLiteral("a series response without a valid Series Instance UID"));
    const bool utf8 = toUtf8(ds);
    s.modality = text(ds, DCM_Modality, utf8);
    s.seriesDescription = text(ds, DCM_SeriesDescription, utf8);
    s.seriesNumber = text(ds, DCM_SeriesNumber, utf8);
    bool ok = false;
    const long long n = text(ds, DCM_NumberOfSeriesRelatedInstances, utf8).toLongLong(&ok);
    s.instances = ok && n >= 0 && n <= 10'000'000 ? int(n) : -1;
    return s;
}

} // namespace palpate
