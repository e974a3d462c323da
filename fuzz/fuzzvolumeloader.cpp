// SPDX-License-Identifier: MIT
// Feeds arbitrary bytes to loadVolume() through a file whose name selects one reader. Any crash, sanitizer
// report or leak is a bug; an error result is the expected answer to garbage.
#include "fuzzinput.h"

#include "core/io/volumeloader.h"

#include <QCoreApplication>
#include <QLoggingCategory>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    static const bool quiet = [] {
        QLoggingCategory::setFilterRules(QStringLiteral("*.debug=false\n*.warning=false"));
        return true;
    }();
    (void)quiet;
    const QString path = palpate::fuzz::writeInput(data, size, PALPATE_FUZZ_EXTENSION);
    palpate::LoadOptions options;
    const palpate::LoadResult r = palpate::loadVolume(path, options);
    if (r.ok() && r.volume->voxelCount() > 0)
        (void)r.volume->maxValue(); // touch every voxel once
    return 0;
}
