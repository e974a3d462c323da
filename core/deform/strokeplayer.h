// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationengine.h"
#include "core/deform/strokescript.h"

#include <vector>

namespace palpate {

// Plays scripted strokes through a DeformationEngine exactly as the probe tools do: a grab is one grab of the
// whole drag, a push sweeps its sphere in steps of at most sweepStepFraction of its radius (a push that meets
// no tissue leaves no log entry), and each stroke ends with the engine's settle(). The result is the stroke's
// composed delta (one undo step) and the strokes the engine logged for it.
class StrokePlayer
{
public:
    static constexpr double sweepStepFraction = 0.25;

    struct Played
    {
        DeformationDelta delta; // composed: first before and last after per node
        std::vector<Stroke> strokes;
    };
    static Played play(DeformationEngine &engine, const ScriptedStroke &stroke);
};

} // namespace palpate
