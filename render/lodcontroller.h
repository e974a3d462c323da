// SPDX-License-Identifier: MIT
#pragma once

namespace palpate {

// Interactive level of detail: while the user interacts, picks a resolution scale (and, below a floor, a
// larger sample distance) from the measured GPU frame time so frames hold the target time. Cost is roughly
// proportional to pixels x samples, so the next scale is the current one times sqrt(target / measured),
// damped and limited to 25% change per frame so successive images never jump; idle gives full quality.
// An interaction starts at the level the last one ended on, unless the last full-quality frame says that level
// would cost more than the target (a first drag, or a view that grew, as a bigger layout makes it): then at the
// level that frame's cost predicts, so a drag on a big view does not open with a full-quality frame or two.
class LodController
{
public:
    void setTargetMs(double ms) { m_targetMs = ms > 1.0 ? ms : 1.0; }

    void setInteracting(bool on);
    bool interacting() const { return m_interacting; }
    // Feed each interactive frame's GPU time; returns whether the scales changed.
    bool frameFinished(double gpuMs);
    // Feed each full-quality (idle) frame's time: what the next interaction's first level is predicted from.
    void fullFrameFinished(double ms);

    double resolutionScale() const { return m_interacting ? m_resolution : 1.0; }
    double sampleScale() const { return m_interacting ? m_sample : 1.0; }

    static constexpr double minResolution = 0.125;
    static constexpr double maxSampleScale = 2.0;

private:
    void setCost(double cost); // resolution^2 / sampleScale, split as frameFinished does

    double m_targetMs = 50.0;
    double m_fullMs = -1.0; // the last full-quality frame; -1: none seen
    bool m_interacting = false;
    double m_resolution = 1.0; // remembered between interactions: the next drag starts where the last ended
    double m_sample = 1.0;
};

} // namespace palpate
