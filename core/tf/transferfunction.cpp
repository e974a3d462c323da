// SPDX-License-Identifier: MIT
#include "core/tf/transferfunction.h"

#include "core/tf/initialtransferfunction.h"

#include <algorithm>
#include <atomic>

namespace palpate {

namespace {

// Revisions are unique across all transfer functions, so a renderer that is handed a different TF object
// whose revision happens to equal the old one's still re-uploads.
std::uint64_t nextRevision()
{
    static std::atomic<std::uint64_t> counter { 1 };
    return ++counter;
}

template<typename P, typename Get>
auto interpolate(const std::vector<P> &pts, double v, Get get) -> decltype(get(pts.front()))
{
    if (v <= pts.front().value)
        return get(pts.front());
    if (v >= pts.back().value)
        return get(pts.back());
    auto hi = std::upper_bound(pts.begin(), pts.end(), v, [](double x, const P &p) { return x < p.value; });
    auto lo = hi - 1;
    const double span = hi->value - lo->value;
    const double f = span > 0.0 ? (v - lo->value) / span : 1.0;
    return get(*lo) * decltype(get(*lo))(1.0 - f) + get(*hi) * decltype(get(*lo))(f);
}

} // namespace

void TransferFunction::touch()
{
    m_revision = nextRevision();
}

void TransferFunction::setPoints(std::vector<TfPoint> points)
{
    std::stable_sort(
        points.begin(), points.end(), [](const TfPoint &a, const TfPoint &b) { return a.value < b.value; });
    m_points = std::move(points);
    touch();
}

int TransferFunction::addPoint(const TfPoint &p)
{
    auto it = std::upper_bound(
        m_points.begin(), m_points.end(), p.value, [](double v, const TfPoint &q) { return v < q.value; });
    it = m_points.insert(it, p);
    touch();
    return int(it - m_points.begin());
}

void TransferFunction::setPoint(int index, const TfPoint &p)
{
    if (index < 0 || index >= int(m_points.size()))
        return;
    m_points[std::size_t(index)] = p;
    std::stable_sort(
        m_points.begin(), m_points.end(), [](const TfPoint &a, const TfPoint &b) { return a.value < b.value; });
    touch();
}

void TransferFunction::removePoint(int index)
{
    if (index < 0 || index >= int(m_points.size()))
        return;
    m_points.erase(m_points.begin() + index);
    touch();
}

void TransferFunction::setStiffnessCurve(std::vector<StiffnessPoint> curve)
{
    std::stable_sort(
        curve.begin(), curve.end(), [](const StiffnessPoint &a, const StiffnessPoint &b) { return a.value < b.value; });
    m_stiffness = std::move(curve);
    touch();
}

glm::vec4 TransferFunction::sample(double value) const
{
    if (m_points.empty())
        return glm::vec4(0.0f);
    return glm::vec4(
        interpolate(m_points, value, [](const TfPoint &p) { return glm::dvec4(glm::dvec3(p.color), p.opacity); }));
}

double TransferFunction::sampleStiffness(double value) const
{
    if (m_stiffness.empty())
        return 0.0;
    return interpolate(m_stiffness, value, [](const StiffnessPoint &p) { return p.stiffness; });
}

std::vector<glm::vec4> TransferFunction::bake(double lo, double hi, int n) const
{
    std::vector<glm::vec4> out(std::size_t(std::max(n, 0)));
    for (int i = 0; i < n; ++i) {
        const double v = n > 1 ? lo + (hi - lo) * double(i) / double(n - 1) : lo;
        out[std::size_t(i)] = sample(v);
    }
    return out;
}

TransferFunction TransferFunction::defaultRamp(const Histogram &histogram)
{
    double lo = histogram.percentile(0.02);
    double hi = histogram.percentile(0.98);
    if (!(hi > lo)) {
        lo = histogram.lo;
        hi = histogram.hi > histogram.lo ? histogram.hi : histogram.lo + 1.0;
    }
    return windowRamp(lo, hi);
}

} // namespace palpate
