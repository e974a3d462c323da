// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsstudy.h"

#include <optional>

class DcmDataset;

namespace palpate {

// Turns one C-FIND response identifier into a table row. The dataset comes from a server and may be anything:
// a response without a well-formed instance UID is dropped (*why says so), since it could be neither expanded
// nor retrieved and its UID names a cache folder; every text is cut to a sane length, numbers that do not parse
// become "unknown". Non-ASCII text is converted to UTF-8 by its Specific Character Set where DCMTK can.
// fuzz/fuzz_pacsfind.cpp feeds this malformed datasets.
class PacsFindResponse
{
public:
    static std::optional<PacsStudy> study(DcmDataset &identifier, QString *why = nullptr);
    static std::optional<PacsSeries> series(DcmDataset &identifier, QString *why = nullptr);

    // 1-64 characters of digits and dots, starting and ending with a digit, no empty component (PS3.5 9.1).
    static bool isValidUid(const QString &uid);

    static constexpr int kMaxTextLength = 256;
};

} // namespace palpate
