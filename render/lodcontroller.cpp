// SPDX-License-Identifier: MIT
#include "render/lodcontroller.h"

#include <algorithm>
#include <cmath>

namespace palpate {

void LodController::setInteracting(bool on)
{
    if (on && !m_interacting && m_fullMs > 0.0) {
        const double cost = m_resolution * m_resolution / m_sample;
        if (m_fullMs * cost > m_targetMs)
            setCost(m_targetMs / m_fullMs);
    }
    m_interacting = on;
}

void LodController::fullFrameFinished(double ms)
{
    if (!m_interacting && ms > 0.0)
        m_fullMs = ms;
}

void LodController::setCost(double want)
{
    const double minCost = minResolution * minResolution / maxSampleScale;
    want = std::clamp(want, minCost, 1.0);
    // Spend resolution first (cheap to see), the sample distance only once resolution is at its floor.
    double res = std::sqrt(want);
    double samp = 1.0;
    if (res < minResolution) {
        res = minResolution;
        samp = std::min(maxSampleScale, minResolution * minResolution / want);
    }
    m_resolution = res;
    m_sample = samp;
}

bool LodController::frameFinished(double gpuMs)
{
    if (!m_interacting || !(gpuMs > 0.0))
        return false;
    // Work ~ resolution^2 * (1 / sampleScale): express the current level as one "cost" number.
    const double cost = m_resolution * m_resolution / m_sample;
    double want = cost * m_targetMs / gpuMs;
    want = std::clamp(want, cost * 0.5625, cost * 1.5625); // at most 25% per axis per frame
    const double before = m_resolution, beforeSample = m_sample;
    setCost(want);
    return std::abs(m_resolution - before) > 0.01 || std::abs(m_sample - beforeSample) > 0.01;
}

} // namespace palpate
