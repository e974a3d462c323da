// SPDX-License-Identifier: MIT
#pragma once

namespace palpate {

// The physical limits of 3D ChainMail (Gibson 1997), stated as fractions of the rest link length so that the
// spread of a deformation in mm does not depend on the node spacing (DESIGN.md). A link between two
// neighbours along axis a with rest length h may shorten to h*(1-compression), lengthen to h*(1+stretch) and
// shear sideways by up to shear*h along each other axis. A node's stiffness s in [0,1] (Enhanced ChainMail,
// Schill 1998) scales the slack of its links by 1-s; a link takes the mean of its two nodes.
//
// The defaults keep the field's Jacobian small (|du/dX| <= 0.1), so that the shader's three fixed-point
// inverse iterations converge to well under a hundredth of a voxel for drags of a few centimetres.
struct ChainMailParams
{
    double compression = 0.10;
    double stretch = 0.10;
    double shear = 0.08;
    // Gauss-Seidel smoothing sweeps over the moved nodes after each wave; each step stays within every link.
    int relaxIterations = 0;
    bool pinBorder = false; // the nodes on the box faces never move

    bool operator==(const ChainMailParams &) const = default;
    bool isValid() const
    {
        return compression >= 0.0 && compression < 1.0 && stretch >= 0.0 && shear >= 0.0 && relaxIterations >= 0
            && relaxIterations <= 1000;
    }
};

} // namespace palpate
