// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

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
    // iteration 1 is y + s(y), iterations 2..k the fixed-point step X <- y - u(X); 0 gives y. lastArg, if given:
    // where the last iteration read its field.
    glm::dvec3 inverse(const glm::vec3 *u, const glm::vec3 *s, const glm::dvec3 &y, int iterations,
        glm::dvec3 *lastArg = nullptr) const
    {
        glm::dvec3 x = y;
        glm::dvec3 arg = y;
        if (iterations >= 1)
            x = y + at(s, y);
        for (int i = 1; i < iterations; ++i) {
            arg = x;
            x = y - at(u, x);
        }
        if (lastArg)
            *lastArg = arg;
        return x;
    }

private:
    glm::ivec3 m_n;
    glm::dvec3 m_spacing, m_hi;
    std::int64_t m_sy, m_sz;
};

} // namespace palpate
