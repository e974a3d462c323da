// SPDX-License-Identifier: MIT
#include "app/headlesscommands.h"

#include "core/io/volumeloader.h"
#include "core/io/volumewriter.h"

#include <cstdio>

namespace palpate {

int runConvertCommand(const CommandLine &cl)
{
    const LoadResult r = loadVolume(inputSource(cl), cl.load);
    if (!r.ok()) {
        std::fprintf(stderr, "palpate: %s\n", qPrintable(r.message()));
        return 1;
    }
    for (const QString &w : r.warnings)
        std::fprintf(stderr, "palpate: warning: %s\n", qPrintable(w));
    QString error;
    if (!saveVolume(*r.volume, cl.output, &error)) {
        std::fprintf(stderr, "palpate: cannot write %s: %s\n", qPrintable(cl.output), qPrintable(error));
        return 1;
    }
    return 0;
}

} // namespace palpate
