// SPDX-License-Identifier: MIT
#pragma once

namespace palpate {

// Interactive level of detail: while the user interacts, picks a resolution scale (and, below a floor, a
// larger sample distance) from the measured GPU frame time so frames hold the target time. Cost is roughly
// proportional to pixels x samples, so the next scale is the current one times sqrt(target / measured),
// damped and limited to 25% change per frame so successive images never jump; idle gives full quality.
class LodController
{
public:
    void setTargetMs(double ms) { m_targetMs = ms > 1.0 ? ms : 1.0; }

    void setInteracting(bool on);
    bool interacting() const { return m_interacting; }
    // Feed each interactive frame's GPU time; returns whether the scales changed.
    bool frameFinished(double gpuMs);

    double resolutionScale() const { return m_interacting ? m_resolution : 1.0; }
    double sampleScale() const { return m_interacting ? m_sample : 1.0; }

    static constexpr double minResolution = 0.125;
    static constexpr double maxSampleScale = 2.0;

private:
    double m_targetMs = 50.0;
    bool m_interacting = false;
    double m_resolution = 1.0; // remembered between interactions: the next drag starts where the last ended
    double m_sample = 1.0;
};

} // namespace palpate
