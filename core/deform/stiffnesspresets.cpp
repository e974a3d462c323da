// SPDX-License-Identifier: MIT
#include "core/deform/stiffnesspresets.h"

namespace palpate::stiffness {

std::vector<StiffnessPoint> uniformSoftTissue()
{
    return {};
}

std::vector<StiffnessPoint> ctBoneRigid()
{
    // Fat (about -100 HU) a little softer than muscle would be nice, but a ramp there would make the limits
    // vary inside ordinary soft tissue; keep all of it equally soft and make only bone rigid.
    return { { -1000.0, 0.0 }, { 250.0, 0.0 }, { 300.0, 1.0 }, { 3000.0, 1.0 } };
}

} // namespace palpate::stiffness
