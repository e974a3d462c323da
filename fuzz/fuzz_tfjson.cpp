// SPDX-License-Identifier: MIT
// Feeds arbitrary bytes to TransferFunction::fromJson (presets, --tf files, sessions, recovery). An error is the
// expected answer; a crash, leak or sanitizer report is a bug. A TF that parses must round-trip exactly.
#include "fuzzinput.h"

#include "core/tf/transferfunction.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    palpate::fuzz::quietLogging();
    const QByteArray json(reinterpret_cast<const char *>(data), qsizetype(size));
    const std::optional<palpate::TransferFunction> tf = palpate::TransferFunction::fromJson(json);
    if (!tf)
        return 0;
    (void)tf->sample(0.0);
    (void)tf->bake(-1000.0, 1000.0, 16);
    const std::optional<palpate::TransferFunction> again = palpate::TransferFunction::fromJson(tf->toJson());
    if (!again || !(*again == *tf))
        std::abort(); // toJson/fromJson promise an exact round trip
    return 0;
}
