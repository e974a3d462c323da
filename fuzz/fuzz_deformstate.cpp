// SPDX-License-Identifier: MIT
// Feeds arbitrary bytes to DeformationStateFile::load (teem's NRRD parser plus our field checks) through a file,
// as File ▸ Load Deformation and crash recovery do. An error is the expected answer; a crash, leak or sanitizer
// report is a bug.
#include "fuzzinput.h"

#include "core/deform/deformationstatefile.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    palpate::fuzz::quietLogging();
    const QString path = palpate::fuzz::writeInput(data, size, ".nrrd");
    QString error;
    const std::optional<palpate::DeformationState> s = palpate::DeformationStateFile::load(path, &error);
    if (s) {
        // A state that loads must be usable: sample the field once at its centre.
        (void)s->field.sample(s->field.boxSizeMm() * 0.5);
    }
    return 0;
}
