// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QLoggingCategory>
#include <QString>
#include <QStringList>

namespace palpate {

// What a reader returns: a volume, or the path and the reason it could not make one.
struct LoadResult
{
    VolumePtr volume;
    QString path;
    QString error; // empty on success; a sentence a user can act on
    QStringList warnings; // loaded, but something deserves attention (non-uniform spacing, ...)
    bool needsRawParameters = false; // a headerless file: ask for dims/type (the RAW import dialog)
    bool cancelled = false;

    bool ok() const { return volume != nullptr && error.isEmpty(); }
    QString message() const { return path.isEmpty() ? error : QStringLiteral("%1: %2").arg(path, error); }

    // A loaded volume; each warning is also logged under `category`, naming the file.
    static LoadResult success(
        const QString &path, VolumePtr volume, QStringList warnings, const QLoggingCategory &category)
    {
        for (const QString &w : warnings)
            qCWarning(category).noquote() << path << w;
        LoadResult r;
        r.path = path;
        r.volume = std::move(volume);
        r.warnings = std::move(warnings);
        return r;
    }

    static LoadResult failure(const QString &path, const QString &why)
    {
        LoadResult r;
        r.path = path;
        r.error = why;
        return r;
    }
};

} // namespace palpate
