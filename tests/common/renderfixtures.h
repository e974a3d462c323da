// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/camera.h"
#include "core/raycast/rgbaimage.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <QImage>
#include <QString>

namespace palpate::test {

// Small synthetic volumes for golden-image tests: a soft shell with a window, an inner blob and a linear ramp,
// so composite, projections, isosurfaces and shading all have structure to show.
VolumePtr makeShellVolume(const glm::ivec3 &dims, VoxelType type, const glm::dvec3 &spacing = glm::dvec3(1.0),
    const glm::dmat3 &direction = glm::dmat3(1.0), double lo = 0.0, double hi = 255.0);

// Opacity ramp over the data range: clear below 25%, semi-transparent, opaque near the top.
TransferFunction makeTestTf(double lo, double hi);

// A perspective camera looking at the volume's centre from an oblique direction.
Camera makeObliqueCamera(const Volume &v, bool orthographic = false);

QImage toQImage(const RgbaImage &img);
double psnr(const QImage &a, const QImage &b); // over RGB; +inf when identical
// The largest |a - b| of any RGB channel of any pixel (255 when the sizes differ): a local error that a
// whole-image PSNR averages away shows here.
int maxChannelDifference(const QImage &a, const QImage &b);
// Writes a, b and |a-b| (x8) under the temp dir; returns the folder for the failure message.
QString writeDiffImages(const QString &name, const QImage &a, const QImage &b);
bool nonBlank(const QImage &img); // any pixel clearly above black

} // namespace palpate::test
