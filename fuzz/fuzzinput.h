// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <cstddef>
#include <cstdint>

namespace palpate::fuzz {

// Readers take paths (as the app does), so each input is written to one file per process, named with the
// extension that selects the reader under test, in a private temporary folder.
QString writeInput(const std::uint8_t *data, std::size_t size, const char *fileNameSuffix);

// Once per process: silences Qt logging (garbage input makes readers warn on every execution, which would
// dominate the time) and caps volume allocations (PALPATE_MAX_VOLUME_MB, below libFuzzer's -malloc_limit_mb)
// so that a header asking for more memory than a fuzzing job has is refused as it would be on a small machine.
void quietLogging();

} // namespace palpate::fuzz
