// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/tissueclass.h"

#include <algorithm>

namespace palpate {

// The physical limits of 3D ChainMail (Gibson 1997) per tissue class, stated as fractions of the rest link
// length so that the spread of a deformation in mm does not depend on the node spacing (DESIGN.md), plus the
// elastic relaxation and the anchoring of the box faces.
//
// The soft-tissue limits are tenths, not hundredths: a move D spreads over about D / limit of tissue, so at
// about 0.3 a 20 mm grab is gone within about 60 mm, and the influence distance of each stroke pins what lies
// beyond. Compression 0.34 and shear 0.32 are as large as invertibility allows (1 - c > 2 s) with a little to
// spare (README, "Deformation model", for the measured figures).
struct ChainMailParams
{
    TissueLimits tissue = {
        LinkLimits { 0.34, 3.0, 0.32 }, // void: gives way as soft tissue does, and stretches freely
        LinkLimits { 0.34, 0.5, 0.32 }, // soft tissue
        LinkLimits { 0.1, 0.1, 0.08 }, // stiff tissue
        LinkLimits { 0.0, 0.0, 0.0 }, // bone: rigid
    };
    // Gauss-Seidel smoothing sweeps over the moved nodes after each drag step (Gibson's elastic relaxation,
    // clamped to every link's limits, seeds and anchored nodes fixed), and after release (settle()).
    int relaxIterations = 4;
    int settleIterations = 16;
    // The box faces stay where they are: tissue on them never moves, air on them only slides along them, so
    // nothing leaves the volume box (ChainMail::isPinned).
    bool pinBorder = true;

    LinkLimits &limits(TissueClass c) { return tissue[std::size_t(c)]; }
    const LinkLimits &limits(TissueClass c) const { return tissue[std::size_t(c)]; }

    // The same limits for every class (state files written before tissue classes existed).
    static ChainMailParams uniform(double compression, double stretch, double shear)
    {
        ChainMailParams p;
        p.tissue.fill(LinkLimits { compression, stretch, shear });
        return p;
    }

    bool operator==(const ChainMailParams &) const = default;

    // Each class in range (state files are checked against this).
    bool isValid() const
    {
        for (const LinkLimits &l : tissue)
            if (!(l.compression >= 0.0 && l.compression < 1.0 && l.stretch >= 0.0 && l.stretch <= 100.0
                    && l.shear >= 0.0 && l.shear <= 100.0))
                return false;
        return relaxIterations >= 0 && relaxIterations <= 1000 && settleIterations >= 0 && settleIterations <= 1000;
    }
    // Every link keeps det(I + J) > 0: 1 - c > 2 s for each class (tissueclass.h). The Tissue dialog refuses
    // limits that fail this; older state files may hold such limits and still load.
    bool isInvertible() const
    {
        return std::all_of(
            tissue.begin(), tissue.end(), [](const LinkLimits &l) { return 1.0 - l.compression > 2.0 * l.shear; });
    }
};

} // namespace palpate
