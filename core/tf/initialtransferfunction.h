// SPDX-License-Identifier: MIT
#pragma once

#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <QString>

namespace palpate {

// The transfer function a freshly opened volume starts with — a useless default is a top complaint about
// other tools. In order: the preset the volume names (metadata "DefaultTransferFunction", e.g. the built-in
// phantom's), the file's own display window (DICOM WindowCenter/WindowWidth), the CT soft-tissue preset for CT,
// and otherwise a ramp over the 2nd–98th percentile of the histogram.
// A choice that would show (almost) nothing of the volume — a CT whose values all lie outside the soft-tissue
// preset, a window beside the data — falls back to the ramp.
TransferFunction initialTransferFunction(const Volume &volume);

// The same choice, and when it fell back, a sentence that says so (for the status bar); empty otherwise.
struct InitialTransferFunction
{
    TransferFunction tf;
    QString fallbackNote;
};
InitialTransferFunction chooseInitialTransferFunction(const Volume &volume);

// The fraction of the volume's voxels (by its histogram) that tf gives an opacity of at least 1/255.
double visibleFraction(const TransferFunction &tf, const Histogram &histogram);
// Below this fraction a first choice counts as showing (almost) nothing.
inline constexpr double kMinVisibleFraction = 0.002;

// A ramp over [lo, hi] in data units: transparent below lo, opaque-ish at hi.
TransferFunction windowRamp(double lo, double hi);

} // namespace palpate
