// SPDX-License-Identifier: MIT
#include "core/deform/jacobian.h"

#include <algorithm>

namespace palpate {

namespace {

// The derivative of the trilinear field of cell i0 at local coordinates f ∈ [0,1]³ (node units / spacing);
// `value`, when given, gets u there from the same corners.
glm::dmat3 cellJacobian(
    const DisplacementField &field, const glm::ivec3 &i0, const glm::dvec3 &f, glm::dvec3 *value = nullptr)
{
    const glm::dvec3 h = field.nodeSpacingMm();
    auto u = [&](int dx, int dy, int dz) {
        return glm::dvec3(field.at(field.nodeIndex(i0.x + dx, i0.y + dy, i0.z + dz)));
    };
    glm::dvec3 du[3] { glm::dvec3(0.0), glm::dvec3(0.0), glm::dvec3(0.0) };
    for (int c = 0; c < 2; ++c) {
        for (int b = 0; b < 2; ++b) {
            // x derivative: weights over (b, c) in y, z
            const double wyz = (b ? f.y : 1.0 - f.y) * (c ? f.z : 1.0 - f.z);
            du[0] += wyz * (u(1, b, c) - u(0, b, c));
            const double wxz = (b ? f.x : 1.0 - f.x) * (c ? f.z : 1.0 - f.z); // b indexes x here
            du[1] += wxz * (u(b, 1, c) - u(b, 0, c));
            const double wxy = (b ? f.x : 1.0 - f.x) * (c ? f.y : 1.0 - f.y); // b: x, c: y
            du[2] += wxy * (u(b, c, 1) - u(b, c, 0));
        }
    }
    if (value) {
        *value = glm::dvec3(0.0);
        for (int c = 0; c < 2; ++c)
            for (int b = 0; b < 2; ++b)
                for (int a = 0; a < 2; ++a)
                    *value += (a ? f.x : 1.0 - f.x) * (b ? f.y : 1.0 - f.y) * (c ? f.z : 1.0 - f.z) * u(a, b, c);
    }
    glm::dmat3 j(1.0);
    for (int axis = 0; axis < 3; ++axis)
        j[axis] += du[axis] / h[axis]; // column `axis` is ∂φ/∂X_axis
    return j;
}

} // namespace

glm::dmat3 Jacobian::at(const DisplacementField &field, const glm::dvec3 &restBoxMm, glm::dvec3 *u)
{
    if (field.isEmpty()) {
        if (u)
            *u = glm::dvec3(0.0);
        return glm::dmat3(1.0);
    }
    const glm::ivec3 n = field.nodes();
    const glm::dvec3 g = glm::clamp(restBoxMm / field.nodeSpacingMm(), glm::dvec3(0.0), glm::dvec3(n - 1));
    const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(g)), n - 2);
    return cellJacobian(field, i0, g - glm::dvec3(i0), u);
}

double Jacobian::minimumDeterminant(const DisplacementField &field)
{
    if (field.isEmpty())
        return 1.0;
    const glm::ivec3 n = field.nodes();
    double lo = 1.0;
    bool any = false;
    for (int c = 0; c + 1 < n.z; ++c)
        for (int b = 0; b + 1 < n.y; ++b)
            for (int a = 0; a + 1 < n.x; ++a)
                for (int corner = 0; corner < 8; ++corner) {
                    const glm::dvec3 f(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
                    const double d = glm::determinant(cellJacobian(field, glm::ivec3(a, b, c), f));
                    lo = any ? std::min(lo, d) : d;
                    any = true;
                }
    return lo;
}

} // namespace palpate
