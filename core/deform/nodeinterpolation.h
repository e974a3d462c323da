// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <cmath>
#include <cstdint>

namespace palpate {

// Trilinear interpolation of per-node vectors (x fastest) on a regular grid of `nodes` nodes `spacingMm` apart,
// clamped to the border nodes, and the inverse phi^-1 built on it: the one definition that DisplacementField's
// sample()/inverse() and the slice resampler's pixel loop share (the set-up — spacing, bounds, strides — is done
// once here, so the loop pays only the arithmetic). Needs at least two nodes per axis.
class NodeInterpolation
{
public:
    NodeInterpolation(const glm::ivec3 &nodes, const glm::dvec3 &spacingMm)
        : m_n(nodes), m_spacing(spacingMm), m_hi(glm::dvec3(nodes - 1)), m_sy(nodes.x),
          m_sz(std::int64_t(nodes.x) * nodes.y)
    {
    }

    // values at a point in box mm.
    glm::dvec3 at(const glm::vec3 *values, const glm::dvec3 &boxMm) const
    {
        const glm::dvec3 g = glm::clamp(boxMm / m_spacing, glm::dvec3(0.0), m_hi);
        const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(g)), m_n - 2);
        const glm::dvec3 f = g - glm::dvec3(i0);
        const glm::vec3 *c = values + (i0.x + m_sy * i0.y + m_sz * i0.z);
        const std::int64_t y = m_sy, z = m_sz;
        const glm::dvec3 c00 = glm::mix(glm::dvec3(c[0]), glm::dvec3(c[1]), f.x);
        const glm::dvec3 c10 = glm::mix(glm::dvec3(c[y]), glm::dvec3(c[y + 1]), f.x);
        const glm::dvec3 c01 = glm::mix(glm::dvec3(c[z]), glm::dvec3(c[z + 1]), f.x);
        const glm::dvec3 c11 = glm::mix(glm::dvec3(c[z + y]), glm::dvec3(c[z + y + 1]), f.x);
        return glm::mix(glm::mix(c00, c10, f.y), glm::mix(c01, c11, f.y), f.z);
    }

    // X = phi^-1(y) from the forward displacement u and the inverse start s (DisplacementField::inverse):
    // iteration 1 is y + s(y), iterations 2..k Newton steps (newtonStep); 0 gives y. lastArg, if given: where
    // the last iteration read its field.
    glm::dvec3 inverse(const glm::vec3 *u, const glm::vec3 *s, const glm::dvec3 &y, int iterations,
        glm::dvec3 *lastArg = nullptr) const
    {
        glm::dvec3 x = y;
        glm::dvec3 arg = y;
        if (iterations >= 1)
            x = y + at(s, y);
        for (int i = 1; i < iterations; ++i) {
            arg = x;
            x = newtonStep(u, y, x);
        }
        if (lastArg)
            *lastArg = arg;
        return x;
    }

    // One Newton step towards phi(X) = X + u(X) = y from x: x - J(x)^-1 (phi(x) - y), with J the exact derivative
    // of the trilinear u in the cell that holds x; along an axis where x lies beyond the grid u is clamped, so that
    // column is zero. Newton, not the fixed-point step X <- y - u(X): tissue limits of tenths let |du/dX| pass 1
    // (air stretches freely), where the fixed point stalls or diverges. raycast_sample.glsl does the same in floats.
    glm::dvec3 newtonStep(const glm::vec3 *u, const glm::dvec3 &y, const glm::dvec3 &x) const
    {
        const glm::dvec3 gRaw = x / m_spacing;
        const glm::dvec3 g = glm::clamp(gRaw, glm::dvec3(0.0), m_hi);
        const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(g)), m_n - 2);
        const glm::dvec3 f = g - glm::dvec3(i0);
        const glm::vec3 *c = u + (i0.x + m_sy * i0.y + m_sz * i0.z);
        const std::int64_t sy = m_sy, sz = m_sz;
        const glm::dvec3 c000(c[0]), c100(c[1]), c010(c[sy]), c110(c[sy + 1]);
        const glm::dvec3 c001(c[sz]), c101(c[sz + 1]), c011(c[sz + sy]), c111(c[sz + sy + 1]);
        const glm::dvec3 x00 = glm::mix(c000, c100, f.x), x10 = glm::mix(c010, c110, f.x);
        const glm::dvec3 x01 = glm::mix(c001, c101, f.x), x11 = glm::mix(c011, c111, f.x);
        const glm::dvec3 v = glm::mix(glm::mix(x00, x10, f.y), glm::mix(x01, x11, f.y), f.z);
        const glm::dvec3 dx
            = glm::mix(glm::mix(c100 - c000, c110 - c010, f.y), glm::mix(c101 - c001, c111 - c011, f.y), f.z);
        const glm::dvec3 dy = glm::mix(x10 - x00, x11 - x01, f.z);
        const glm::dvec3 dz = glm::mix(x01, x11, f.y) - glm::mix(x00, x10, f.y);
        auto in = [&](int a) { return gRaw[a] >= 0.0 && gRaw[a] <= m_hi[a] ? 1.0 / m_spacing[a] : 0.0; };
        const glm::dmat3 j = glm::dmat3(1.0) + glm::dmat3(dx * in(0), dy * in(1), dz * in(2));
        const double det = glm::determinant(j);
        if (!(std::abs(det) > 1e-12))
            return y - v; // a degenerate cell (a folded state loaded from a file): the fixed-point step
        return x - glm::inverse(j) * (x + v - y);
    }

private:
    glm::ivec3 m_n;
    glm::dvec3 m_spacing, m_hi;
    std::int64_t m_sy, m_sz;
};

} // namespace palpate
