// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QImage>
#include <QString>

namespace palpate::test {

// A volume whose value changes at every voxel (smooth, so trilinear sampling is well behaved): any move of the
// tissue changes the slices. uint16, n³, isotropic `spacing` mm, origin and direction as given.
VolumePtr patternVolume(int n, double spacing, const glm::dvec3 &origin = glm::dvec3(0.0));

// Points on the inspection tests' QSettings at a fresh temporary folder (IniFormat) so they never touch the
// user's settings; call first in initTestCase().
void isolateSettings(const QString &folder);

// Pixels that differ between two images of one size.
int differingPixels(const QImage &a, const QImage &b);

} // namespace palpate::test
