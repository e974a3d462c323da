// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QString>
#include <QStringList>

namespace palpate {

// What a reader returns: a volume, or the path and the reason it could not make one.
struct LoadResult
{
    VolumePtr volume;
    QString path;
    QString error;           // empty on success; a sentence a user can act on
    QStringList warnings;    // loaded, but something deserves attention (non-uniform spacing, ...)
    bool needsRawParameters = false; // a headerless file: ask for dims/type (the RAW import dialog)
    bool cancelled = false;

    bool ok() const { return volume != nullptr && error.isEmpty(); }
    QString message() const { return path.isEmpty() ? error : QStringLiteral("%1: %2").arg(path, error); }

    static LoadResult failure(const QString &path, const QString &why)
    {
        LoadResult r;
        r.path = path;
        r.error = why;
        return r;
    }
};

} // namespace palpate
