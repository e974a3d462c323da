// SPDX-License-Identifier: MIT
// Feeds arbitrary bytes to SessionFile::load, the entry point of File ▸ Open Session, `palpate FILE.palpate` and
// `--session`, through a `.palpate` file. An error is the expected answer (and must say why); a crash, leak or
// sanitizer report is a bug. A session that loads must survive File ▸ Save Session: its JSON reads back equal.
#include "fuzzinput.h"

#include "core/session/sessionfile.h"

#include <cstdlib>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    palpate::fuzz::quietLogging();
    const QString path = palpate::fuzz::writeInput(data, size, ".palpate");
    QString error;
    const std::optional<palpate::Session> s = palpate::SessionFile::load(path, &error);
    if (!s) {
        if (!error.contains(path))
            std::abort(); // every refusal names the file and says why
        return 0;
    }
    // What opening a session does with it short of GL and widgets: the TF is sampled and baked for the renderer.
    (void)s->transferFunction.sample(0.0);
    (void)s->transferFunction.bake(-1000.0, 1000.0, 16);
    const std::optional<palpate::Session> again = palpate::Session::fromJson(s->toJson(), &error);
    if (!again || !(*again == *s))
        std::abort(); // toJson/fromJson promise an exact round trip
    return 0;
}
