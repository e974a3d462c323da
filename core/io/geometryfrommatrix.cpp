// SPDX-License-Identifier: MIT
#include "core/io/geometryfrommatrix.h"

#include <cmath>

namespace palpate {

namespace {
const glm::dmat4 kFlipXY
    = glm::dmat4(glm::dvec4(-1, 0, 0, 0), glm::dvec4(0, -1, 0, 0), glm::dvec4(0, 0, 1, 0), glm::dvec4(0, 0, 0, 1));
}

bool geometryFromLpsAffine(const glm::dmat4 &a, VolumeGeometry &g, QStringList *warnings, QString *error)
{
    for (int c = 0; c < 3; ++c) {
        const glm::dvec3 col(a[c]);
        const double len = glm::length(col);
        if (!(len > 0.0) || !std::isfinite(len)) {
            if (error)
                *error = QStringLiteral("axis %1 of the orientation matrix has zero or invalid length").arg(c);
            return false;
        }
        g.spacing[c] = len;
        g.direction[c] = col / len;
    }
    g.origin = glm::dvec3(a[3]);
    if (!std::isfinite(g.origin.x) || !std::isfinite(g.origin.y) || !std::isfinite(g.origin.z)) {
        if (error)
            *error = QStringLiteral("the origin is not finite");
        return false;
    }
    if (std::abs(glm::determinant(g.direction)) < 1e-6) {
        if (error)
            *error = QStringLiteral("the orientation matrix is singular");
        return false;
    }
    const double shear = std::max({ std::abs(glm::dot(g.direction[0], g.direction[1])),
        std::abs(glm::dot(g.direction[0], g.direction[2])), std::abs(glm::dot(g.direction[1], g.direction[2])) });
    if (shear > 1e-3 && warnings)
        *warnings << QStringLiteral("the axes are not orthogonal (sheared affine, cos %1): kept as written")
                         .arg(shear, 0, 'g', 3);
    return true;
}

bool geometryFromRasAffine(const glm::dmat4 &ras, VolumeGeometry &g, QStringList *warnings, QString *error)
{
    return geometryFromLpsAffine(kFlipXY * ras, g, warnings, error);
}

glm::dmat4 lpsAffine(const VolumeGeometry &g)
{
    glm::dmat4 a(1.0);
    for (int c = 0; c < 3; ++c)
        a[c] = glm::dvec4(g.direction[c] * g.spacing[c], 0.0);
    a[3] = glm::dvec4(g.origin, 1.0);
    return a;
}

glm::dmat4 rasAffine(const VolumeGeometry &g)
{
    return kFlipXY * lpsAffine(g);
}

} // namespace palpate
