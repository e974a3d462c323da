// SPDX-License-Identifier: MIT
// Feeds arbitrary bytes to loadVolume() through a file whose name selects one reader. Any crash, sanitizer
// report or leak is a bug; an error result is the expected answer to garbage. The RAW harness (PALPATE_FUZZ_RAW)
// also takes the import dialog's parameters from the input's first bytes (fuzz/rawfuzzinput.h).
#include "fuzzinput.h"
#include "rawfuzzinput.h"

#include "core/io/volumeloader.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    palpate::fuzz::quietLogging();
    palpate::LoadOptions options;
#ifdef PALPATE_FUZZ_RAW
    const std::optional<palpate::RawParameters> raw = palpate::fuzz::rawParametersFromPrefix(data, size);
    if (!raw)
        return 0;
    options.raw = *raw;
    data += palpate::fuzz::kRawPrefixBytes;
    size -= palpate::fuzz::kRawPrefixBytes;
#endif
    const QString path = palpate::fuzz::writeInput(data, size, PALPATE_FUZZ_EXTENSION);
    const palpate::LoadResult r = palpate::loadVolume(path, options);
    if (r.ok() && r.volume->voxelCount() > 0)
        (void)r.volume->maxValue(); // touch every voxel once
    return 0;
}
