// SPDX-License-Identifier: MIT
#include "core/io/rawlayout.h"

#include <limits>

namespace palpate {

std::int64_t RawLayout::dataBytes() const
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
        return -1;
    const auto limit = std::numeric_limits<std::int64_t>::max();
    std::int64_t n = dims.x;
    for (std::int64_t d : { std::int64_t(dims.y), std::int64_t(dims.z), std::int64_t(sampleBytes()) }) {
        if (n > limit / d)
            return -1;
        n *= d;
    }
    return n;
}

} // namespace palpate
