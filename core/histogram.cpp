// SPDX-License-Identifier: MIT
#include "core/histogram.h"

#include <algorithm>
#include <numeric>

namespace palpate {

std::uint64_t Histogram::total() const
{
    return std::accumulate(counts.begin(), counts.end(), std::uint64_t { 0 });
}

double Histogram::binWidth() const
{
    return counts.empty() ? 0.0 : (hi - lo) / double(counts.size());
}

double Histogram::binCentre(int bin) const
{
    return lo + (bin + 0.5) * binWidth();
}

double Histogram::percentile(double fraction) const
{
    const std::uint64_t n = total();
    if (n == 0)
        return lo;
    const double target = std::clamp(fraction, 0.0, 1.0) * double(n);
    double cumulative = 0.0;
    for (std::size_t b = 0; b < counts.size(); ++b) {
        const double next = cumulative + double(counts[b]);
        if (next >= target && counts[b] > 0) {
            const double within = (target - cumulative) / double(counts[b]);
            return lo + (double(b) + within) * binWidth();
        }
        cumulative = next;
    }
    return hi;
}

} // namespace palpate
