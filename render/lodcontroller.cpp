// SPDX-License-Identifier: MIT
#include "render/lodcontroller.h"

#include <algorithm>
#include <cmath>

namespace palpate {

void LodController::setInteracting(bool on)
{
    m_interacting = on;
}

bool LodController::frameFinished(double gpuMs)
{
    if (!m_interacting || !(gpuMs > 0.0))
        return false;
    // Work ~ resolution^2 * (1 / sampleScale): express the current level as one "cost" number.
    const double cost = m_resolution * m_resolution / m_sample;
    double want = cost * m_targetMs / gpuMs;
    want = std::clamp(want, cost * 0.5625, cost * 1.5625); // at most 25% per axis per frame
    const double minCost = minResolution * minResolution / maxSampleScale;
    want = std::clamp(want, minCost, 1.0);
    // Spend resolution first (cheap to see), the sample distance only once resolution is at its floor.
    double res = std::sqrt(want);
    double samp = 1.0;
    if (res < minResolution) {
        res = minResolution;
        samp = std::min(maxSampleScale, minResolution * minResolution / want);
    }
    const bool changed = std::abs(res - m_resolution) > 0.01 || std::abs(samp - m_sample) > 0.01;
    m_resolution = res;
    m_sample = samp;
    return changed;
}

} // namespace palpate
