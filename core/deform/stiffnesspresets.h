// SPDX-License-Identifier: MIT
#pragma once

#include "core/tf/transferfunction.h"

#include <vector>

namespace palpate {

// Stiffness curves (value -> 0 soft .. 1 rigid) for TransferFunction::setStiffnessCurve.
namespace stiffness {

// Uniform soft tissue: an empty curve, which TransferFunction::sampleStiffness reads as 0 everywhere.
std::vector<StiffnessPoint> uniformSoftTissue();

// CT in HU: air, fat and soft tissue soft, a short ramp from 250 HU, bone at 300 HU and above rigid.
std::vector<StiffnessPoint> ctBoneRigid();

} // namespace stiffness
} // namespace palpate
