// SPDX-License-Identifier: MIT
#pragma once

#include "core/tf/transferfunction.h"
#include "core/volume.h"

namespace palpate {

// The transfer function a freshly opened volume starts with — a useless default is a top complaint about
// other tools. In order: the preset the volume names (metadata "DefaultTransferFunction", e.g. the built-in
// phantom's), the file's own display window (DICOM WindowCenter/WindowWidth), the CT soft-tissue preset for CT,
// and otherwise a ramp over the 2nd–98th percentile of the histogram.
TransferFunction initialTransferFunction(const Volume &volume);

// A ramp over [lo, hi] in data units: transparent below lo, opaque-ish at hi.
TransferFunction windowRamp(double lo, double hi);

} // namespace palpate
