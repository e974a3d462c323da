// SPDX-License-Identifier: MIT
#include "dcmtk/config/osconfig.h" // DCMTK requires its configuration first

#include "core/io/allocationlimit.h"
#include "core/io/dicomdataset.h"
#include "core/io/dicomheader.h"

#include "dcmtk/dcmdata/dcrledrg.h"
#include "dcmtk/dcmdata/dctk.h"
#include "dcmtk/dcmjpeg/djdecode.h"
#include "dcmtk/dcmjpls/djdecode.h"
#include "dcmtk/oflog/oflog.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QTemporaryFile>

#include <zlib.h>

#include <algorithm>
#include <cmath>

namespace palpate {

void ensureDicomCodecs()
{
    // A function-local static is initialised exactly once even when several loader threads race here;
    // DCMTK's registration itself is not thread-safe.
    static const bool registered = [] {
        OFLog::configure(OFLogger::ERROR_LOG_LEVEL);
        DcmRLEDecoderRegistration::registerCodecs();
        DJDecoderRegistration::registerCodecs();
        DJLSDecoderRegistration::registerCodecs();
        return true;
    }();
    (void)registered;
}

QString DicomHeader::unsupportedSyntaxReason() const
{
    const QString ts = transferSyntaxUid;
    if (ts.startsWith(u"1.2.840.10008.1.2.4.9") || ts.startsWith(u"1.2.840.10008.1.2.4.20"))
        return QStringLiteral("JPEG 2000 compressed DICOM (transfer syntax %1) is not supported: Debian's DCMTK has no "
                              "JPEG 2000 decoder; convert it first, e.g. with gdcmconv --raw")
            .arg(ts);
    if (ts.startsWith(u"1.2.840.10008.1.2.4.10") || ts == u"1.2.840.10008.1.2.4.100")
        return QStringLiteral("MPEG video DICOM (transfer syntax %1) is not supported").arg(ts);
    return {};
}

QString DicomHeader::splitKey() const
{
    QString key = QStringLiteral("%1|%2x%3").arg(seriesInstanceUid).arg(columns).arg(rows);
    if (orientation) {
        for (double c : *orientation)
            key += QLatin1Char('|') + QString::number(std::round(c * 1000.0) / 1000.0 + 0.0, 'f', 3);
    }
    return key;
}

void fillDicomHeader(DcmDataset *ds, DcmMetaInfo *meta, DicomHeader &h)
{
    h.sopClassUid = dicomString(ds, DCM_SOPClassUID);
    if (meta) {
        h.transferSyntaxUid = dicomString(meta, DCM_TransferSyntaxUID);
        if (h.sopClassUid.isEmpty())
            h.sopClassUid = dicomString(meta, DCM_MediaStorageSOPClassUID);
    }
    if (h.transferSyntaxUid.isEmpty())
        h.transferSyntaxUid = QString::fromLatin1(DcmXfer(ds->getOriginalXfer()).getXferID());
    h.isDirectory = h.sopClassUid == QLatin1String(UID_MediaStorageDirectoryStorage)
        || ds->tagExists(DCM_DirectoryRecordSequence);
    h.seriesInstanceUid = dicomString(ds, DCM_SeriesInstanceUID);
    h.modality = dicomString(ds, DCM_Modality);
    h.patientName = dicomString(ds, DCM_PatientName).replace(QLatin1Char('^'), QLatin1Char(' ')).trimmed();
    h.patientId = dicomString(ds, DCM_PatientID);
    h.studyDate = dicomString(ds, DCM_StudyDate);
    h.studyDescription = dicomString(ds, DCM_StudyDescription);
    h.seriesDescription = dicomString(ds, DCM_SeriesDescription);
    h.manufacturer = dicomString(ds, DCM_Manufacturer);
    h.photometric = dicomString(ds, DCM_PhotometricInterpretation);
    h.windowCenter = dicomString(ds, DCM_WindowCenter);
    h.windowWidth = dicomString(ds, DCM_WindowWidth);
    h.doseUnits = dicomString(ds, DCM_DoseUnits);
    h.seriesNumber = dicomInt(ds, DCM_SeriesNumber).value_or(0);
    h.instanceNumber = dicomInt(ds, DCM_InstanceNumber).value_or(0);
    h.rows = dicomInt(ds, DCM_Rows).value_or(0);
    h.columns = dicomInt(ds, DCM_Columns).value_or(0);
    h.frames = std::max(1, dicomInt(ds, DCM_NumberOfFrames).value_or(1));
    h.samplesPerPixel = dicomInt(ds, DCM_SamplesPerPixel).value_or(1);
    h.bitsAllocated = dicomInt(ds, DCM_BitsAllocated).value_or(0);
    h.bitsStored = dicomInt(ds, DCM_BitsStored).value_or(h.bitsAllocated);
    h.pixelRepresentation = dicomInt(ds, DCM_PixelRepresentation).value_or(0);
    h.hasPixelData
        = ds->tagExists(DCM_PixelData) || ds->tagExists(DCM_FloatPixelData) || ds->tagExists(DCM_DoubleFloatPixelData);
    h.hasModalityLut = ds->tagExists(DCM_ModalityLUTSequence);
    h.hasPerFrameGroups = ds->tagExists(DCM_PerFrameFunctionalGroupsSequence);

    // Enhanced objects keep geometry in the functional groups; the first frame stands for the file here.
    DcmItem *shared = dicomSequenceItem(ds, DCM_SharedFunctionalGroupsSequence, 0);
    DcmItem *first = dicomSequenceItem(ds, DCM_PerFrameFunctionalGroupsSequence, 0);
    auto ipp = dicomVector<3>(ds, DCM_ImagePositionPatient);
    if (!ipp)
        ipp = functionalGroupVector<3>(first, shared, DCM_PlanePositionSequence, DCM_ImagePositionPatient);
    if (ipp)
        h.position = glm::dvec3((*ipp)[0], (*ipp)[1], (*ipp)[2]);
    h.orientation = dicomVector<6>(ds, DCM_ImageOrientationPatient);
    if (!h.orientation)
        h.orientation
            = functionalGroupVector<6>(first, shared, DCM_PlaneOrientationSequence, DCM_ImageOrientationPatient);
    auto ps = dicomVector<2>(ds, DCM_PixelSpacing);
    if (!ps)
        ps = functionalGroupVector<2>(first, shared, DCM_PixelMeasuresSequence, DCM_PixelSpacing);
    if (!ps)
        ps = dicomVector<2>(ds, DCM_ImagerPixelSpacing);
    if (ps && (*ps)[0] > 0.0 && (*ps)[1] > 0.0)
        h.pixelSpacing = glm::dvec2((*ps)[0], (*ps)[1]);
    h.slope = dicomDouble(ds, DCM_RescaleSlope).value_or(1.0);
    h.intercept = dicomDouble(ds, DCM_RescaleIntercept).value_or(0.0);
    if (!ds->tagExists(DCM_RescaleSlope)) {
        if (auto s = functionalGroupVector<1>(first, shared, DCM_PixelValueTransformationSequence, DCM_RescaleSlope))
            h.slope = (*s)[0];
        if (auto i
            = functionalGroupVector<1>(first, shared, DCM_PixelValueTransformationSequence, DCM_RescaleIntercept))
            h.intercept = (*i)[0];
    }
    if (h.slope == 0.0 || !std::isfinite(h.slope))
        h.slope = 1.0; // a zero slope would erase the image; it means "absent" in practice
    if (!std::isfinite(h.intercept))
        h.intercept = 0.0;
    h.sliceThickness = dicomDouble(ds, DCM_SliceThickness).value_or(0.0);
    h.spacingBetweenSlices = dicomDouble(ds, DCM_SpacingBetweenSlices).value_or(0.0);
    h.doseGridScaling = dicomDouble(ds, DCM_DoseGridScaling).value_or(0.0);
    h.gridFrameOffsets = dicomDoubles(ds, DCM_GridFrameOffsetVector);
}

namespace {

OFCondition dicomError(const char *text)
{
    return makeOFCondition(OFM_dcmdata, 1001, OF_error, text);
}

// Deflated Explicit VR Little Endian: DCMTK inflates the dataset as it parses and, not knowing how many bytes
// remain, allocates whatever length an element claims before reading it (a fuzzed 10 KB file asked for 3 GB).
// So such a file is inflated here first, within deflate's ratio and the volume allocation limit, into a
// temporary file that DCMTK reads as plain explicit little endian, checking every length against the bytes left;
// the file's own meta header is kept. False when the file is not deflated (c untouched).
bool loadDeflatedDicom(DcmFileFormat &ff, const QString &path, Uint32 maxReadLength, OFCondition &c)
{
    const OFFilename name(QFile::encodeName(path).constData());
    DcmFileFormat meta;
    if (meta.loadFile(name, EXS_Unknown, EGL_noChange, maxReadLength, ERM_metaOnly).bad())
        return false;
    OFString ts;
    if (meta.getMetaInfo()->findAndGetOFString(DCM_TransferSyntaxUID, ts).bad()
        || ts != UID_DeflatedExplicitVRLittleEndianTransferSyntax)
        return false;
    Uint32 groupLength = 0;
    if (meta.getMetaInfo()->findAndGetUint32(DCM_FileMetaInformationGroupLength, groupLength).bad()) {
        c = dicomError("deflated DICOM without a meta group length");
        return true;
    }
    QFile in(path);
    // The preamble, "DICM", the group length element (12 bytes) and the rest of the meta group.
    const qint64 start = 128 + 4 + 12 + qint64(groupLength);
    if (!in.open(QIODevice::ReadOnly) || in.size() < start || !in.seek(start)) {
        c = dicomError("deflated DICOM shorter than its meta header says");
        return true;
    }
    const QByteArray packed = in.readAll();
    const std::int64_t cap
        = std::min<std::int64_t>(kMaxDeflateRatio * (std::int64_t(packed.size()) + 64), volumeByteLimit());
    z_stream z {};
    if (inflateInit2(&z, -MAX_WBITS) != Z_OK) { // DICOM's deflate is raw (PS3.5 A.5)
        c = dicomError("zlib cannot inflate");
        return true;
    }
    z.next_in = reinterpret_cast<Bytef *>(const_cast<char *>(packed.constData()));
    z.avail_in = uInt(packed.size());
    QByteArray plain;
    int rc = Z_OK;
    char chunk[65536];
    while (rc == Z_OK) {
        z.next_out = reinterpret_cast<Bytef *>(chunk);
        z.avail_out = sizeof chunk;
        rc = inflate(&z, Z_NO_FLUSH);
        const qint64 got = qint64(sizeof chunk - z.avail_out);
        if (std::int64_t(plain.size()) + got > cap) {
            rc = Z_MEM_ERROR;
            break;
        }
        plain.append(chunk, got);
        if (rc == Z_BUF_ERROR && z.avail_in == 0)
            break; // truncated: parse what inflated
    }
    inflateEnd(&z);
    if (rc == Z_MEM_ERROR || rc == Z_DATA_ERROR || rc == Z_NEED_DICT || rc == Z_STREAM_ERROR) {
        c = dicomError(rc == Z_MEM_ERROR ? "deflated DICOM inflates past what its size or memory allows"
                                         : "deflated DICOM is corrupt");
        return true;
    }
    QTemporaryFile tmp;
    if (!tmp.open() || tmp.write(plain) != plain.size() || !tmp.flush()) {
        c = dicomError("cannot write the inflated DICOM dataset to a temporary file");
        return true;
    }
    plain = QByteArray();
    DcmFileFormat inflated;
    c = inflated.loadFile(OFFilename(QFile::encodeName(tmp.fileName()).constData()), EXS_LittleEndianExplicit,
        EGL_noChange, DCM_MaxReadLength, ERM_dataset);
    if (c.good()) {
        // Every value is in memory (DCM_MaxReadLength: no delayed loading from the temporary file, which goes now).
        inflated.loadAllDataIntoMemory();
        ff = inflated;
        *ff.getMetaInfo() = *meta.getMetaInfo();
    }
    return true;
}

} // namespace

OFCondition loadDicomFileFormat(DcmFileFormat &ff, const QString &path, Uint32 maxReadLength)
{
    ensureDicomCodecs();
    const OFFilename name(QFile::encodeName(path).constData());
    OFCondition c;
    if (loadDeflatedDicom(ff, path, maxReadLength, c))
        return c;
    c = ff.loadFile(name, EXS_Unknown, EGL_noChange, maxReadLength, ERM_autoDetect);
    if (c.good())
        return c;
    // DCMTK's guess of the syntax of a preamble-less dataset (pydicom's no_meta.dcm) can fail where an
    // explicit choice works; try the common ones before giving up, and report the first error.
    for (E_TransferSyntax x : { EXS_LittleEndianExplicit, EXS_LittleEndianImplicit, EXS_BigEndianExplicit }) {
        DcmFileFormat attempt; // a fresh object: a failed load leaves the first one in an odd state
        if (attempt.loadFile(name, x, EGL_noChange, maxReadLength, ERM_dataset).good()
            && (attempt.getDataset()->tagExists(DCM_SOPClassUID)
                || attempt.getDataset()->tagExists(DCM_SeriesInstanceUID)
                || attempt.getDataset()->tagExists(DCM_Rows))) {
            ff = attempt;
            return EC_Normal;
        }
    }
    ff.clear();
    return c;
}

std::optional<DicomHeader> readDicomHeader(const QString &path, QString *error)
{
    DcmFileFormat ff;
    // Elements over 4 KiB (pixel data, big private blobs) are left on disk: the scan only needs the tags.
    const OFCondition c = loadDicomFileFormat(ff, path, 4096);
    if (c.bad()) {
        if (error)
            *error = QStringLiteral("not readable as DICOM (%1)").arg(QString::fromLatin1(c.text()));
        return std::nullopt;
    }
    DicomHeader h;
    h.path = path;
    fillDicomHeader(ff.getDataset(), ff.getMetaInfo(), h);
    return h;
}

std::optional<std::vector<QString>> readDicomDirectory(const QString &path, QString *error)
{
    ensureDicomCodecs();
    DcmFileFormat ff;
    const OFCondition c = ff.loadFile(OFFilename(QFile::encodeName(path).constData()));
    if (c.bad()) {
        if (error)
            *error = QStringLiteral("DICOMDIR not readable (%1)").arg(QString::fromLatin1(c.text()));
        return std::nullopt;
    }
    DcmSequenceOfItems *records = nullptr;
    if (ff.getDataset()->findAndGetSequence(DCM_DirectoryRecordSequence, records).bad() || !records) {
        if (error)
            *error = QStringLiteral("DICOMDIR has no directory records");
        return std::nullopt;
    }
    const QDir base = QFileInfo(path).absoluteDir();
    std::vector<QString> files;
    for (unsigned long i = 0; i < records->card(); ++i) {
        DcmItem *rec = records->getItem(i);
        OFString fileId;
        if (!rec || rec->findAndGetOFStringArray(DCM_ReferencedFileID, fileId).bad() || fileId.empty())
            continue;
        // File IDs are backslash-separated components, upper case on the medium; disks may differ in case.
        const QStringList parts
            = QString::fromLatin1(fileId.c_str()).trimmed().split(QLatin1Char('\\'), Qt::SkipEmptyParts);
        QDir dir = base;
        QString resolved;
        for (int p = 0; p < parts.size(); ++p) {
            QString name = parts[p].trimmed();
            if (!dir.exists(name)) {
                const auto all = dir.entryList(QDir::AllEntries | QDir::NoDotAndDotDot);
                auto it = std::find_if(all.begin(), all.end(),
                    [&](const QString &e) { return e.compare(name, Qt::CaseInsensitive) == 0; });
                if (it == all.end())
                    break;
                name = *it;
            }
            if (p + 1 == parts.size())
                resolved = dir.filePath(name);
            else if (!dir.cd(name))
                break;
        }
        if (!resolved.isEmpty() && QFileInfo(resolved).isFile())
            files.push_back(QDir::cleanPath(resolved));
    }
    return files;
}

} // namespace palpate
