// SPDX-License-Identifier: MIT
#include "core/deform/displacementfield.h"
#include "core/deform/nodeinterpolation.h"

#include <algorithm>
#include <atomic>
#include <cmath>

namespace palpate {

namespace {
std::uint64_t nextRevision()
{
    static std::atomic<std::uint64_t> counter { 1 };
    return ++counter;
}
} // namespace

DisplacementField::DisplacementField(const glm::ivec3 &nodes, const glm::dvec3 &boxSizeMm)
    : m_nodes(glm::max(nodes, glm::ivec3(2))), m_box(boxSizeMm),
      m_u(std::size_t(m_nodes.x) * std::size_t(m_nodes.y) * std::size_t(m_nodes.z), glm::vec3(0.0f)),
      m_revision(nextRevision())
{
}

glm::dvec3 DisplacementField::nodeSpacingMm() const
{
    return m_box / glm::dvec3(glm::max(m_nodes - 1, glm::ivec3(1)));
}

glm::dvec3 DisplacementField::nodeRestPosition(int a, int b, int c) const
{
    return glm::dvec3(a, b, c) * nodeSpacingMm();
}

void DisplacementField::set(std::int64_t node, const glm::vec3 &u)
{
    m_u[std::size_t(node)] = u;
}

glm::dvec3 DisplacementField::sampleNodes(const std::vector<glm::vec3> &values, const glm::dvec3 &boxMm) const
{
    if (isEmpty() || values.size() != m_u.size())
        return glm::dvec3(0.0);
    return NodeInterpolation(m_nodes, nodeSpacingMm()).at(values.data(), boxMm);
}

glm::dvec3 DisplacementField::inverse(const glm::dvec3 &deformedBoxMm, int iterations, glm::dvec3 *lastArg) const
{
    if (isEmpty()) { // no field: u = 0, so every step gives y
        if (lastArg)
            *lastArg = deformedBoxMm;
        return deformedBoxMm;
    }
    return NodeInterpolation(m_nodes, nodeSpacingMm())
        .inverse(m_u.data(), inverseStart().data(), deformedBoxMm, iterations, lastArg);
}

glm::dvec3 DisplacementField::newtonStep(const glm::dvec3 &y, const glm::dvec3 &x) const
{
    return isEmpty() ? y : NodeInterpolation(m_nodes, nodeSpacingMm()).newtonStep(m_u.data(), y, x);
}

bool DisplacementField::isZero() const
{
    return std::all_of(m_u.begin(), m_u.end(), [](const glm::vec3 &u) { return u == glm::vec3(0.0f); });
}

float DisplacementField::maxMagnitude() const
{
    float m = 0.0f;
    for (const glm::vec3 &u : m_u)
        m = std::max(m, glm::length(u));
    return m;
}

DisplacementField DisplacementField::resampled(const glm::ivec3 &nodes) const
{
    DisplacementField out(nodes, m_box);
    for (int c = 0; c < out.m_nodes.z; ++c)
        for (int b = 0; b < out.m_nodes.y; ++b)
            for (int a = 0; a < out.m_nodes.x; ++a)
                out.m_u[std::size_t(out.nodeIndex(a, b, c))] = glm::vec3(sample(out.nodeRestPosition(a, b, c)));
    return out;
}

void DisplacementField::touch()
{
    m_revision = nextRevision();
    m_start.invalidateAll();
}

void DisplacementField::touch(const glm::ivec3 &lo, const glm::ivec3 &hi)
{
    m_revision = nextRevision();
    m_start.invalidate(lo, hi);
}

} // namespace palpate
