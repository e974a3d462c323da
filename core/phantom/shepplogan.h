// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

namespace palpate {

// The 3D "Modified Shepp–Logan" head phantom of Schabel's MATLAB phantom3d (ten ellipsoids: Toft's
// higher-contrast 2D modification of Shepp & Logan 1974, extended to 3D), in CT Hounsfield units, int16,
// n³ voxels over a 256 mm cube centred at the origin (1 mm voxels at n = 256).
//
// Axes: phantom x → LPS +x (patient left), phantom y → anterior (LPS −y), phantom z → superior (LPS +z).
//
// Densities: phantom3d adds intensities 1, −0.8, −0.2, −0.2, 0.1 × 6 (giving skull 1.0, brain 0.2, ventricles
// 0.0, lesions 0.3). A single linear map cannot make both the skull bone-like and the brain tissue-like, and it
// would give the ventricles the value of air, so each ellipsoid adds its own HU instead, over air at −1000:
//   skull +2000 (→ +1000 HU, bone), brain −970 (→ 30 HU, grey/white matter),
//   ventricles −25 (→ 5 HU, CSF), the six small ellipsoids +20 (→ 50 HU, enhancing lesions).
// Order of the density levels is the same as phantom3d's, so the picture looks the same in a brain window.
VolumePtr sheppLogan3D(int n = 256, QString *error = nullptr);

// The phantom's value in HU at a point in phantom coordinates ([-1, 1]³ spans the 256 mm box).
double sheppLoganHU(const glm::dvec3 &phantomPoint);

} // namespace palpate
