// SPDX-License-Identifier: MIT
#include "core/deform/teemio.h"
#include "core/io/savefilecommit.h"

#include <QRegularExpression>
#include <QSaveFile>
#include <QStringList>

#include <teem/nrrd.h>

#include <cstdio>
#include <cstdlib>

namespace palpate::teemio {

QString takeError()
{
    char *err = biffGetDone(NRRD);
    const QString all = err ? QString::fromLocal8Bit(err) : QString();
    std::free(err);
    // Biff stacks one line per calling function; the innermost (last) one names the cause.
    QStringList lines = all.split(QLatin1Char('\n'), Qt::SkipEmptyParts);
    while (!lines.isEmpty() && lines.back().trimmed().endsWith(QLatin1Char(':')))
        lines.pop_back();
    QString msg = lines.isEmpty() ? QString() : lines.back().trimmed();
    msg.remove(QRegularExpression(QStringLiteral("^\\[nrrd\\] (_?\\w+: )?")));
    return msg.isEmpty() ? QStringLiteral("unknown teem error") : msg;
}

bool writeNrrd(const Nrrd *nrrd, bool gzip, QByteArray *out, QString *error)
{
    char *buffer = nullptr;
    std::size_t size = 0;
    FILE *mem = open_memstream(&buffer, &size);
    if (!mem) {
        *error = QStringLiteral("cannot open a memory stream");
        return false;
    }
    NrrdIoState *nio = nrrdIoStateNew();
    nio->encoding = gzip ? nrrdEncodingGzip : nrrdEncodingRaw;
    nio->zlibLevel = 6;
    const int rc = nrrdWrite(mem, nrrd, nio);
    nrrdIoStateNix(nio);
    std::fclose(mem); // flushes buffer/size
    if (rc != 0) {
        *error = takeError();
        std::free(buffer);
        return false;
    }
    *out = QByteArray(buffer, qsizetype(size));
    std::free(buffer);
    // Teem writes "space:" before "sizes:". The NRRD format allows any order, but VTK 9.1's vtkNrrdReader (so
    // ParaView) then reads a 4D vector file as one 2D slice; putting "space:" right after "sizes:" suits both.
    const qsizetype end = out->indexOf("\n\n");
    const qsizetype space = out->indexOf("\nspace: ");
    const qsizetype sizes = out->indexOf("\nsizes: ");
    if (end > 0 && space > 0 && sizes > space && sizes < end) {
        const qsizetype spaceEnd = out->indexOf('\n', space + 1);
        const QByteArray spaceLine = out->mid(space, spaceEnd - space);
        out->remove(space, spaceEnd - space);
        const qsizetype sizesAt = out->indexOf("\nsizes: ");
        out->insert(out->indexOf('\n', sizesAt + 1), spaceLine);
    }
    return true;
}

bool saveAtomically(const QString &path, const QByteArray &bytes, QString *error)
{
    QSaveFile file(path);
    if (!file.open(QIODevice::WriteOnly)) {
        *error = QStringLiteral("%1: cannot write: %2").arg(path, file.errorString());
        return false;
    }
    if (file.write(bytes) != bytes.size() || !commitSaveFile(file)) {
        *error = QStringLiteral("%1: writing failed: %2").arg(path, file.errorString());
        file.cancelWriting();
        return false;
    }
    return true;
}

} // namespace palpate::teemio
