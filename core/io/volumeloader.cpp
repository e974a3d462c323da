// SPDX-License-Identifier: MIT
#include "core/io/volumeloader.h"

#include "core/io/denreader.h"
#include "core/io/dicomreader.h"
#include "core/io/iologging.h"
#include "core/io/niftireader.h"
#include "core/io/nrrdreader.h"
#include "core/io/rawnhdrreader.h"
#include "core/io/rawreader.h"
#include "core/io/scivisname.h"
#include "core/io/voreendatreader.h"
#include "core/phantom/phantomsource.h"

#include <QDir>
#include <QFile>
#include <QFileInfo>

namespace palpate {

namespace {

constexpr qint64 kProbeBytes = 1024; // enough for every magic and the start of a text header

// What the probes look at: the path, its lowercase suffix ("den", "nii.gz"), whether it is a folder, its size
// and its first kProbeBytes bytes (empty for a folder).
struct FileProbe
{
    QString path;
    QString suffix;
    bool isDir = false;
    qint64 size = 0;
    QByteArray head;
};

using ProbeFunction = bool (*)(const FileProbe &);
using ReadFunction = LoadResult (*)(const QString &, const LoadOptions &);

struct ReaderEntry
{
    const char *name;
    ProbeFunction probe; // true: this reader owns the file, and its answer (volume or error) is final
    ReadFunction read;
};

bool probeDen(const FileProbe &f)
{
    if (f.isDir)
        return false;
    // An Open SciVis name that fits the size exactly is a stronger statement than a 6-byte-header coincidence.
    if (const auto name = parseSciVisName(f.path)) {
        RawLayout layout;
        layout.dims = name->dims;
        layout.type = name->type;
        layout.float64Source = name->float64;
        if (layout.dataBytes() == f.size)
            return false;
    }
    // A content match (formats.md §1d steps 1–2) on any extension; a .den that matches neither falls through to
    // the headerless path, whose message then says why it is not a DEN.
    return probeDenHeader(f.path).has_value();
}

bool probeVoreenText(const FileProbe &f)
{
    return !f.isDir && f.suffix == u"dat" && looksLikeVoreenDatText(f.head);
}

bool probeNrrd(const FileProbe &f)
{
    return !f.isDir && (f.head.startsWith("NRRD000") || f.suffix == u"nhdr") && looksLikeNrrd(f.path);
}

bool probeNifti(const FileProbe &f)
{
    return !f.isDir && looksLikeNifti(f.path);
}

// Folders and DICOMDIRs are DICOM's; a file needs the DICM magic, or a DICOM-ish name before the preamble-less
// tag probe is trusted — a headerless RAW whose first value happens to read as a group-0008 tag stays RAW.
bool probeDicom(const FileProbe &f)
{
    if (f.isDir)
        return true;
    if (f.head.size() >= 132 && f.head.mid(128, 4) == "DICM")
        return true;
    const QString name = QFileInfo(f.path).fileName();
    const bool dicomName = f.suffix.isEmpty() || f.suffix == u"dcm" || f.suffix == u"ima" || f.suffix == u"dicom"
        || name.compare(QStringLiteral("DICOMDIR"), Qt::CaseInsensitive) == 0;
    return dicomName && looksLikeDicom(f.path);
}

// Readers in the order they are tried; the first probe that answers true reads the file.
constexpr ReaderEntry kReaders[] = {
    { "NRRD", &probeNrrd, &readNrrd },
    { "NIfTI", &probeNifti, &readNifti },
    { "DICOM", &probeDicom, &readDicom },
    { "DEN", &probeDen, &readDen },
    { "Voreen .dat", &probeVoreenText, &readVoreenDat },
};

// A `.dat` or `.nhdr` beside a headerless file that names it: opening foo.raw then works like opening foo.dat.
std::optional<LoadResult> readThroughSidecar(const QFileInfo &info, const LoadOptions &options)
{
    const QString base = info.dir().filePath(info.completeBaseName());
    const QString self = info.canonicalFilePath();
    QString ignored;
    if (const QString dat = base + QStringLiteral(".dat"); dat != info.filePath() && QFileInfo::exists(dat)) {
        if (auto h = parseVoreenDat(dat, &ignored); h && QFileInfo(h->dataPath).canonicalFilePath() == self)
            return readVoreenDat(dat, options);
    }
    if (const QString nhdr = base + QStringLiteral(".nhdr"); QFileInfo::exists(nhdr)) {
        if (auto h = parseRawNhdr(nhdr, &ignored); h && QFileInfo(h->dataPath).canonicalFilePath() == self)
            return readRawNhdr(nhdr, options);
    }
    return std::nullopt;
}

// formats.md §1d step 3: a headerless file, with dims and type from the Open SciVis name, a sidecar header or
// the caller's RawParameters (which win field by field).
LoadResult readHeaderless(const FileProbe &f, const LoadOptions &options)
{
    const QFileInfo info(f.path);
    const RawParameters &given = options.raw;
    if (!given.complete()) {
        if (auto r = readThroughSidecar(info, options))
            return *r;
    }
    RawParameters p = given;
    const std::optional<SciVisName> name = parseSciVisName(info.fileName());
    if (name) {
        if (!p.dims)
            p.dims = name->dims;
        if (!p.type && !name->float64)
            p.type = name->type;
    }
    const bool nameFloat64 = name && name->float64 && !given.type;
    std::optional<RawLayout> layout;
    if (nameFloat64) {
        RawParameters q = p;
        q.type = VoxelType::Float32;
        layout = rawLayoutFromParameters(q);
        if (layout)
            layout->float64Source = true;
    } else {
        layout = rawLayoutFromParameters(p);
    }
    if (!layout) {
        QString why = QStringLiteral("a headerless file of %1 bytes: its dimensions and voxel type are unknown "
                                     "(give them, or name it name_WxHxD_type.raw)")
                          .arg(f.size);
        QString denWhy;
        if (f.suffix == u"den" && !probeDenHeader(f.path, &denWhy))
            why = denWhy + QStringLiteral("; ") + why;
        LoadResult r = LoadResult::failure(f.path, why);
        r.needsRawParameters = true;
        return r;
    }
    LoadResult r = readRawVolume(f.path, *layout, options);
    if (r.volume) {
        r.volume->metadata.insert(QStringLiteral("description"), name ? name->name : info.completeBaseName());
        if (name && !given.complete())
            r.volume->metadata.insert(QStringLiteral("format"), QStringLiteral("RAW (Open SciVis name)"));
    } else if (!given.complete() && !r.cancelled) {
        r.needsRawParameters = true; // the name's guess did not fit; let the user say
    }
    return r;
}

} // namespace

bool isPhantomSource(const QString &source)
{
    return isPhantomSourceName(source);
}

LoadResult loadVolume(const QString &path, const LoadOptions &options)
{
    if (path.isEmpty())
        return LoadResult::failure(path, QStringLiteral("no file given"));
    if (isPhantomSource(path))
        return loadPhantom(path);

    const QFileInfo info(path);
    if (!info.exists())
        return LoadResult::failure(path, QStringLiteral("file does not exist"));
    FileProbe f;
    f.path = path;
    f.suffix = info.completeSuffix().toLower();
    if (f.suffix.contains(QLatin1Char('.')) && !f.suffix.endsWith(u".gz"))
        f.suffix = info.suffix().toLower(); // "head.v2.den" is a .den; "ch2.nii.gz" stays "nii.gz"
    f.isDir = info.isDir();
    if (!f.isDir && !info.isFile())
        return LoadResult::failure(path, QStringLiteral("not a regular file (a device, socket or pipe)"));
    if (!f.isDir) {
        QFile file(path);
        if (!file.open(QIODevice::ReadOnly))
            return LoadResult::failure(path, QStringLiteral("cannot open: %1").arg(file.errorString()));
        f.size = file.size();
        if (f.size == 0)
            return LoadResult::failure(path, QStringLiteral("the file is empty (0 bytes)"));
        f.head = file.read(kProbeBytes);
    }

    // The caller's complete RAW parameters (command line, import dialog) override any detection: the user has
    // said what the bytes are.
    if (!f.isDir && options.raw.complete())
        return readHeaderless(f, options);

    for (const ReaderEntry &reader : kReaders) {
        if (reader.probe(f)) {
            qCDebug(lcIo) << path << "is read as" << reader.name;
            LoadResult r = reader.read(path, options);
            if (r.path.isEmpty())
                r.path = path;
            return r;
        }
    }
    if (f.isDir)
        return LoadResult::failure(path, QStringLiteral("is a folder, and no reader recognises its contents"));
    return readHeaderless(f, options);
}

} // namespace palpate
