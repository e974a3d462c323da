// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/camera.h"
#include "core/raycast/rendersettings.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <QString>

#include <vector>

namespace palpate {
class OffscreenRenderer;
}

namespace palpate::bench {

// The parts of ../shared/bench/PROTOCOL.md that `render` and `deform` share: the volume file, the transfer
// function, the camera path and the timing.
VolumePtr readProtocolRaw(const QString &path, QString *error); // name_WxHxD_type.raw, spacing 1
TransferFunction protocolTf(double lo, double hi);
Camera protocolCamera(const Volume &v);

struct TimingOptions
{
    int frames = 15;
    int minFrames = 5;
    int warmup = 3;
    int repeats = 2;
    double maxSeconds = 20.0;
    double azimuthStep = 2.0;
};

struct FrameTiming
{
    double firstMs = 0.0;
    double medianMs = 0.0;
    double minMs = 0.0;
    double maxMs = 0.0;
    std::vector<double> blockMedians;
    int frames = 0;
    double emptyBricks = 0.0; // the skipping's empty-brick fraction at the last frame (interleaved timing)
};

// First frame, warm-up, then `repeats` blocks along the protocol's camera path, each frame until glFinish.
FrameTiming timeFrames(OffscreenRenderer &off, const Volume &volume, const RenderSettings &s, const TimingOptions &o);
double median(std::vector<double> v);

// A/B on a shared, noisy machine: the arms take turns frame by frame along one camera path (each frame drawn
// once per arm at the same camera), so a ratio between arms sees the same load. Warm-up and blocks as above.
struct Arm
{
    RenderSettings settings;
    const DisplacementField *field = nullptr;
    // Another renderer with its own context for this arm (null: the shared one), so that an arm whose textures
    // hold a resampled deformation keeps it between its frames.
    OffscreenRenderer *renderer = nullptr;
};
std::vector<FrameTiming> timeFramesInterleaved(
    OffscreenRenderer &off, const Volume &volume, const std::vector<Arm> &arms, const TimingOptions &o);

// What a user makes: `grabs` DeformationEngine grabs (grid 32, default ChainMail limits) of dragMm, radius
// radiusMm, at fixed material points on the side the protocol camera starts from. *description says which.
DisplacementField userGrabs(
    const VolumeGeometry &geometry, int grabs, double radiusMm, double dragMm, QString *description);

} // namespace palpate::bench
