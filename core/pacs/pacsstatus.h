// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <cstdint>

namespace palpate {

// DIMSE status codes of C-ECHO, C-FIND, C-GET and C-MOVE responses (PS3.4 Annex C, PS3.7 Annex C) in words.
namespace PacsStatus {

constexpr std::uint16_t kSuccess = 0x0000;
constexpr std::uint16_t kCancel = 0xFE00;
constexpr std::uint16_t kSubOperationsWithFailures = 0xB000;

bool isPending(std::uint16_t status); // 0xFF00, 0xFF01
QString text(std::uint16_t status); // "0xA801 (refused: move destination unknown)"

} // namespace PacsStatus

} // namespace palpate
