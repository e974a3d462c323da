// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <cstddef>
#include <cstdint>

namespace palpate::fuzz {

// Readers take paths (as the app does), so each input is written to one file per process, named with the
// extension that selects the reader under test, in a private temporary folder.
QString writeInput(const std::uint8_t *data, std::size_t size, const char *fileNameSuffix);

} // namespace palpate::fuzz
