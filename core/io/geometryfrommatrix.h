// SPDX-License-Identifier: MIT
#pragma once

#include "core/volumegeometry.h"

#include <QStringList>

namespace palpate {

// Spacing, unit direction columns and origin (LPS) from an index-to-world affine whose columns 0..2 are the
// axis steps and column 3 the origin. The RAS variant negates x and y first (NIfTI, NRRD "RAS").
// A sheared affine keeps its (unit, non-orthogonal) columns and adds a warning. False with *error when an
// axis has zero length or the matrix is singular. g.dims is left as it is.
bool geometryFromLpsAffine(const glm::dmat4 &lps, VolumeGeometry &g, QStringList *warnings, QString *error);
bool geometryFromRasAffine(const glm::dmat4 &ras, VolumeGeometry &g, QStringList *warnings, QString *error);

// The inverse: the LPS affine of a geometry, and its RAS form for NIfTI.
glm::dmat4 lpsAffine(const VolumeGeometry &g);
glm::dmat4 rasAffine(const VolumeGeometry &g);

} // namespace palpate
