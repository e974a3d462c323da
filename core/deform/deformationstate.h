// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmailparams.h"
#include "core/deform/displacementfield.h"
#include "core/deform/strokelog.h"
#include "core/volumegeometry.h"

namespace palpate {

// Everything that makes up a deformation: what DeformationStateFile saves and loads.
struct DeformationState
{
    VolumeGeometry volume; // the grid of the volume the field was made for
    DisplacementField field;
    ChainMailParams params;
    StrokeLog strokes;
};

} // namespace palpate
