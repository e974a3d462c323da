// SPDX-License-Identifier: MIT
#include "ui/files/volumeopener.h"

#include "core/io/volumeloader.h"

namespace palpate {

// Kept apart from the flow (volumeopenerflow.cpp) so that code using only the loader-taking overload
// does not need the dispatcher linked in.
LoadResult VolumeOpener::open(QWidget *parent, const QString &path, LoadOptions options, LoadOptions *used)
{
    return open(
        parent, path, std::move(options), [](const QString &p, const LoadOptions &o) { return loadVolume(p, o); },
        used);
}

} // namespace palpate
