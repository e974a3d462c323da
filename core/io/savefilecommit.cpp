// SPDX-License-Identifier: MIT
#include "core/io/savefilecommit.h"

#include <QSaveFile>

namespace palpate {

bool commitSaveFile(QSaveFile &file)
{
    // Not cancelWriting(): it would replace errorString() with "Writing canceled by application". An uncommitted
    // QSaveFile removes its temporary file when destroyed.
    if (!file.flush())
        return false;
    return file.commit();
}

} // namespace palpate
