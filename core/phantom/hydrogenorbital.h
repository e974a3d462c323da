// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

namespace palpate {

// |ψ|² of the hydrogen 3d_z² orbital (n = 3, l = 2, m = 0; Z = 1): ψ ∝ r² e^(−r/3) (3 cos²θ − 1) with r in Bohr
// radii, so |ψ|² ∝ e^(−2r/3) (3z² − r²)². Normalised to 1 at its maximum (on the z axis at r = 6 a₀), float32,
// n³ voxels over a 128 mm cube centred at the origin that spans ±20 a₀ (3.2 mm per a₀). Lobes along ±z (LPS
// superior/inferior), a torus in the xy plane at a quarter of the peak, zero on the nodal cones cos²θ = 1/3.
VolumePtr hydrogenOrbital(int n = 128, QString *error = nullptr);

// The normalised density at a point given in Bohr radii.
double hydrogenOrbitalDensity(const glm::dvec3 &bohr);

} // namespace palpate
