// SPDX-License-Identifier: MIT
#pragma once

#include <array>
#include <cstdint>

namespace palpate {

// What a deformation node is made of, from the volume's values through the transfer function and the
// stiffness curve (NodeMaterial). Each class has its own ChainMail limits (ChainMailParams::tissue).
enum class TissueClass : std::uint8_t {
    Void = 0, // shown as empty by the TF (and, for CT, air and lung): carries no force, never a probe seed
    Soft = 1, // stiffness below 0.5
    Stiff = 2, // stiffness 0.5 up to rigid
    Bone = 3, // rigid (stiffness 1): moves as one body or stays
};
inline constexpr int tissueClassCount = 4;

// How far a link between two neighbours may deform, as fractions of its rest length h: shorten to
// h*(1-compression), lengthen to h*(1+stretch), shear sideways by shear*h along each other axis. A link takes
// the limits of its softer end (void < soft < stiff < bone), so soft tissue around bone takes the deformation,
// bone stays rigid, and air next to tissue gives way as air does.
//
// Invertibility: column a of the field's Jacobian du/dX is a convex blend (the trilinear weights) of the four
// links along axis a of the cell, each contributing its difference over h. With 1 - compression > 2 * shear for
// every class, each link keeps 1 + d_a - |d_b| - |d_c| > 0, so does the blend: I + du/dX is column-diagonally
// dominant with a positive diagonal, det > 0, no fold-over. ChainMailParams::isInvertible checks it.
struct LinkLimits
{
    double compression = 0.0;
    double stretch = 0.0;
    double shear = 0.0;

    bool operator==(const LinkLimits &) const = default;
};

using TissueLimits = std::array<LinkLimits, tissueClassCount>;

const char *tissueClassName(TissueClass c);

} // namespace palpate
