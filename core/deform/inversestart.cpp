// SPDX-License-Identifier: MIT
#include "core/deform/inversestart.h"

#include "core/deform/displacementfield.h"
#include "core/deform/jacobian.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace palpate {

namespace {
// |X + u(X) - y| below which a node counts as solved. Fields outside ChainMail's limits (a fold) may not
// converge; the cap keeps the cost bounded and the result is then the last iterate.
constexpr double toleranceMm = 1e-7;
constexpr int maxIterations = 100;
} // namespace

InverseStart::InverseStart(const InverseStart &other)
{
    std::lock_guard<std::mutex> lock(other.m_mutex);
    m_s = other.m_s;
    m_allStale = other.m_allStale;
    m_lo = other.m_lo;
    m_hi = other.m_hi;
    m_maxOffsetMm = other.m_maxOffsetMm;
    m_lastSolved = other.m_lastSolved;
}

InverseStart &InverseStart::operator=(const InverseStart &other)
{
    if (this == &other)
        return *this;
    InverseStart copy(other);
    std::lock_guard<std::mutex> lock(m_mutex);
    m_s = std::move(copy.m_s);
    m_allStale = copy.m_allStale;
    m_lo = copy.m_lo;
    m_hi = copy.m_hi;
    m_maxOffsetMm = copy.m_maxOffsetMm;
    m_lastSolved = copy.m_lastSolved;
    return *this;
}

void InverseStart::invalidateAll()
{
    std::lock_guard<std::mutex> lock(m_mutex);
    m_allStale = true;
}

void InverseStart::invalidate(const glm::ivec3 &lo, const glm::ivec3 &hi)
{
    if (glm::any(glm::lessThan(hi, lo)))
        return;
    std::lock_guard<std::mutex> lock(m_mutex);
    if (glm::any(glm::lessThan(m_hi, m_lo))) {
        m_lo = lo;
        m_hi = hi;
    } else {
        m_lo = glm::min(m_lo, lo);
        m_hi = glm::max(m_hi, hi);
    }
}

glm::dvec3 InverseStart::solve(const DisplacementField &field, const glm::dvec3 &y)
{
    // Newton on r(X) = X + u(X) - y with the cell's exact trilinear Jacobian, so a node converges in a few steps
    // instead of the fixed-point iteration's ~15; where a Newton step does not shrink the residual (a kink between
    // cells, a near-singular J) the plain step X <- y - u(X) is taken instead.
    glm::dvec3 x = y;
    glm::dvec3 u;
    glm::dmat3 j = Jacobian::at(field, x, &u);
    glm::dvec3 r = x + u - y;
    for (int i = 0; i < maxIterations && glm::dot(r, r) >= toleranceMm * toleranceMm; ++i) {
        glm::dvec3 next = y - u; // the fixed-point step
        if (std::abs(glm::determinant(j)) > 1e-6)
            next = x - glm::inverse(j) * r;
        glm::dvec3 un;
        glm::dmat3 jn = Jacobian::at(field, next, &un);
        glm::dvec3 rn = next + un - y;
        if (glm::dot(rn, rn) >= glm::dot(r, r)) {
            next = y - u;
            jn = Jacobian::at(field, next, &un);
            rn = next + un - y;
        }
        x = next;
        u = un;
        j = jn;
        r = rn;
    }
    return x;
}

const std::vector<glm::vec3> &InverseStart::offsets(const DisplacementField &field) const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    update(field);
    return m_s;
}

std::int64_t InverseStart::lastSolvedNodes() const
{
    std::lock_guard<std::mutex> lock(m_mutex);
    return m_lastSolved;
}

void InverseStart::update(const DisplacementField &field) const
{
    const glm::ivec3 n = field.nodes();
    const std::size_t count = std::size_t(field.nodeCount());
    if (m_s.size() != count) {
        m_s.assign(count, glm::vec3(0.0f));
        m_allStale = true;
    }
    glm::ivec3 lo(0), hi(n - 1);
    if (!m_allStale) {
        if (glm::any(glm::lessThan(m_hi, m_lo)))
            return; // nothing changed
        // Node y's inverse X lies in a cell of a changed node (nodes lo - 1 .. hi + 1) only if y lies within
        // |u(X)| (the new field) or |s_old(y)| (the old one) of that region.
        const float grow = std::max(m_maxOffsetMm, field.maxMagnitude());
        const glm::dvec3 h = field.nodeSpacingMm();
        const glm::dvec3 reach = glm::ceil(glm::dvec3(double(grow)) / h);
        lo = glm::max(m_lo - 1 - glm::ivec3(reach), glm::ivec3(0));
        hi = glm::min(m_hi + 1 + glm::ivec3(reach), n - 1);
    }
    std::vector<int> slices(std::size_t(hi.z - lo.z + 1));
    std::iota(slices.begin(), slices.end(), lo.z);
    QtConcurrent::blockingMap(slices, [&](int c) {
        for (int b = lo.y; b <= hi.y; ++b)
            for (int a = lo.x; a <= hi.x; ++a) {
                const std::size_t i = std::size_t(field.nodeIndex(a, b, c));
                // A node that does not move is its own image, and phi is one-to-one: s = 0, which is also what
                // solve() returns there at once (u at a node is that node's value).
                if (field.values()[i] == glm::vec3(0.0f)) {
                    m_s[i] = glm::vec3(0.0f);
                    continue;
                }
                const glm::dvec3 y = field.nodeRestPosition(a, b, c);
                m_s[i] = glm::vec3(solve(field, y) - y);
            }
    });
    float maxOffset = 0.0f;
    for (const glm::vec3 &s : m_s)
        maxOffset = std::max(maxOffset, glm::length(s));
    m_maxOffsetMm = maxOffset;
    m_lastSolved = std::int64_t(hi.x - lo.x + 1) * (hi.y - lo.y + 1) * (hi.z - lo.z + 1);
    m_allStale = false;
    m_lo = glm::ivec3(0);
    m_hi = glm::ivec3(-1);
}

} // namespace palpate
