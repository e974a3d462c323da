// SPDX-License-Identifier: MIT
#include "core/raycast/tftable.h"

#include <algorithm>
#include <cmath>

namespace palpate {

double TfTable::coordinate(double value) const
{
    const double span = hi > lo ? hi - lo : 1.0;
    return (value - lo) / span * double(size() - 1);
}

glm::vec4 TfTable::lookup(double u) const
{
    if (entries.empty())
        return glm::vec4(0.0f);
    const double c = std::clamp(u, 0.0, double(size() - 1));
    const int i0 = std::min(int(c), size() - 1);
    const int i1 = std::min(i0 + 1, size() - 1);
    const float f = float(c - double(i0));
    return entries[std::size_t(i0)] * (1.0f - f) + entries[std::size_t(i1)] * f;
}

bool TfTable::anyOpaque(double u0, double u1) const
{
    if (entries.empty() || !(u0 <= u1))
        return !entries.empty(); // NaN ranges: stay conservative
    const int n = size();
    const int a = std::clamp(int(std::floor(u0)), 0, n - 1);
    const int b = std::clamp(int(std::ceil(u1)), 0, n - 1);
    return opaquePrefix[std::size_t(b) + 1] - opaquePrefix[std::size_t(a)] > 0;
}

TfTable bakeTfTable(const TransferFunction &tf, double lo, double hi, int size, double opacityExponent)
{
    TfTable t;
    t.lo = lo;
    t.hi = hi > lo ? hi : lo + 1.0;
    t.opacityExponent = opacityExponent;
    t.entries = tf.bake(t.lo, t.hi, std::max(size, 2));
    t.opaquePrefix.assign(t.entries.size() + 1, 0);
    for (std::size_t i = 0; i < t.entries.size(); ++i) {
        glm::vec4 &e = t.entries[i];
        e = glm::clamp(e, glm::vec4(0.0f), glm::vec4(1.0f));
        e.a = float(1.0 - std::pow(1.0 - double(e.a), opacityExponent));
        t.opaquePrefix[i + 1] = t.opaquePrefix[i] + (e.a > 0.0f ? 1 : 0);
    }
    return t;
}

} // namespace palpate
