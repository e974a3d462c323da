// SPDX-License-Identifier: MIT
#include "core/deform/strokeplayer.h"

#include "core/deform/deformationgrid.h"
#include "core/deform/deformdeltacomposer.h"

#include <algorithm>
#include <cmath>

namespace palpate {

StrokePlayer::Played StrokePlayer::play(DeformationEngine &engine, const ScriptedStroke &stroke)
{
    const VolumeGeometry &g = engine.volumeGeometry();
    DeformDeltaComposer composer;
    composer.begin(engine.nodes());
    switch (stroke.tool) {
    case ScriptedStroke::Tool::Grab:
        composer.add(engine.grab(DeformationGrid::boxMmFromLps(g, stroke.a), stroke.radius,
            DeformationGrid::boxVectorFromLps(g, stroke.b), stroke.influence));
        break;
    case ScriptedStroke::Tool::Push: {
        const glm::dvec3 from = DeformationGrid::boxMmFromLps(g, stroke.a);
        const glm::dvec3 to = DeformationGrid::boxMmFromLps(g, stroke.b);
        const int steps = std::max(1, int(std::ceil(glm::length(to - from) / (sweepStepFraction * stroke.radius))));
        for (int i = 0; i <= steps; ++i) {
            const DeformationDelta d
                = engine.push(glm::mix(from, to, double(i) / steps), stroke.radius, stroke.influence, to - from, from);
            if (d.isEmpty()) {
                if (d.hasStroke)
                    engine.revert(d); // touched nothing: keep the log free of it
                continue;
            }
            composer.add(d);
        }
        break;
    }
    case ScriptedStroke::Tool::Reset:
        composer.add(engine.reset());
        break;
    }
    if (stroke.tool != ScriptedStroke::Tool::Reset && composer.changed()) {
        const DeformationDelta settled = engine.settle(composer.touchedNodes());
        composer.add(settled);
    }
    return { composer.result(), composer.strokes() };
}

} // namespace palpate
