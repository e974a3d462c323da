// SPDX-License-Identifier: MIT
#include "core/io/volumewriter.h"
#include "core/io/savefilecommit.h"

#include <QFile>
#include <QFileInfo>
#include <QLoggingCategory>
#include <QSaveFile>
#include <QTemporaryDir>

namespace palpate {

Q_LOGGING_CATEGORY(lcWriter, "palpate.io.writer", QtInfoMsg)

bool isWritableVolumePath(const QString &path)
{
    const QString p = path.toLower();
    return p.endsWith(u".nrrd") || p.endsWith(u".nii") || p.endsWith(u".nii.gz");
}

bool saveVolume(const Volume &volume, const QString &path, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = QStringLiteral("%1: %2").arg(path, why);
        qCWarning(lcWriter).noquote() << path << why;
        return false;
    };
    if (!volume.geometry().isValid() || !volume.data())
        return fail(QStringLiteral("the volume is empty or its geometry is invalid"));
    const QString lower = path.toLower();
    const bool nrrd = lower.endsWith(u".nrrd");
    const bool nifti = lower.endsWith(u".nii") || lower.endsWith(u".nii.gz");
    if (!nrrd && !nifti)
        return fail(QStringLiteral("unknown extension: save as .nrrd, .nii or .nii.gz"));

    // teem and nifticlib write to a file name, not a QIODevice, so they write into a private temporary
    // folder and the bytes then go through QSaveFile (atomic rename on commit).
    QTemporaryDir tmp;
    if (!tmp.isValid())
        return fail(QStringLiteral("no temporary folder: %1").arg(tmp.errorString()));
    const QString suffix = nrrd
        ? QStringLiteral("volume.nrrd")
        : (lower.endsWith(u".gz") ? QStringLiteral("volume.nii.gz") : QStringLiteral("volume.nii"));
    const QString tmpPath = tmp.filePath(suffix);
    QString why;
    if (!(nrrd ? writeNrrdFile(volume, tmpPath, &why) : writeNiftiFile(volume, tmpPath, &why)))
        return fail(why);

    QFile in(tmpPath);
    if (!in.open(QIODevice::ReadOnly))
        return fail(QStringLiteral("the written temporary file cannot be read back: %1").arg(in.errorString()));
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        return fail(out.errorString());
    QByteArray chunk;
    while (!(chunk = in.read(1 << 22)).isEmpty()) {
        if (out.write(chunk) != chunk.size()) {
            out.cancelWriting();
            return fail(out.errorString());
        }
    }
    if (in.error() != QFileDevice::NoError) {
        out.cancelWriting();
        return fail(in.errorString());
    }
    if (!commitSaveFile(out))
        return fail(out.errorString());
    return true;
}

} // namespace palpate
