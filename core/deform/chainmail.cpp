// SPDX-License-Identifier: MIT
#include "core/deform/chainmail.h"

#include <QtGlobal>

#include <algorithm>
#include <cmath>

namespace palpate {

void ChainMail::configure(const glm::ivec3 &nodes, const glm::dvec3 &nodeSpacingMm, const ChainMailParams &params)
{
    m_nodes = nodes;
    m_params = params;
    for (int k = 0; k < 3; ++k) {
        for (int a = 0; a < 3; ++a) {
            const double h = nodeSpacingMm[a];
            // Along the link's own axis the far node may run ahead by the stretch and fall back by the
            // compression; across it, either way by the shear.
            m_base[k][a][1] = (k == a ? params.stretch : params.shear) * h;
            m_base[k][a][0] = (k == a ? params.compression : params.shear) * h;
        }
    }
    const std::size_t n = std::size_t(nodes.x) * std::size_t(nodes.y) * std::size_t(nodes.z);
    if (m_stiffness.size() != n)
        m_stiffness.clear();
    if (m_pinned.size() != n)
        m_pinned.clear();
    m_seen.assign(n, 0u);
    m_done.assign(n, 0u);
    m_best.assign(n, 0.0);
    m_wave = 0;
}

void ChainMail::setStiffness(std::vector<float> stiffness)
{
    for (float &s : stiffness)
        s = std::clamp(std::isfinite(s) ? s : 0.0f, 0.0f, 1.0f);
    m_stiffness = std::move(stiffness);
}

void ChainMail::setPinned(std::vector<std::uint8_t> pinned)
{
    m_pinned = std::move(pinned);
}

bool ChainMail::solve(DisplacementField &field, const std::vector<Seed> &seeds, DeltaRecorder &recorder)
{
    Q_ASSERT(field.nodes() == m_nodes);
    // A seed raises or lowers a component by where its target lies from the value before the operation, so
    // a seed lifted past its own target by a stronger neighbour is not pulled back by the lowering wave.
    m_seedStart.resize(seeds.size());
    for (std::size_t i = 0; i < seeds.size(); ++i)
        m_seedStart[i] = field.at(seeds[i].node);
    bool ok = true;
    for (int k = 0; k < 3 && ok; ++k) {
        ok = wave<true>(field, k, seeds, recorder);
        if (ok)
            ok = wave<false>(field, k, seeds, recorder);
    }
    field.touch();
    return ok;
}

template <bool Raise>
bool ChainMail::wave(DisplacementField &field, int k, const std::vector<Seed> &seeds, DeltaRecorder &recorder)
{
    std::vector<glm::vec3> &u = field.mutableValues();
    // Raising wants the largest value first (it is final), lowering the smallest: key = -value or value.
    auto better = [](double cand, double cur) { return Raise ? cand > cur : cand < cur; };
    auto cmp = [](const HeapEntry &x, const HeapEntry &y) { return x.key > y.key; };
    if (++m_wave == 0) {
        std::fill(m_seen.begin(), m_seen.end(), 0u);
        std::fill(m_done.begin(), m_done.end(), 0u);
        m_wave = 1;
    }
    const std::uint32_t w = m_wave;
    m_heap.clear();
    const std::int64_t sx = m_nodes.x;
    for (std::size_t si = 0; si < seeds.size(); ++si) {
        const Seed &s = seeds[si];
        const std::size_t i = std::size_t(s.node);
        const double t = s.target[k];
        if (!better(t, m_seedStart[si][k]) || !better(t, u[i][k]) || (m_seen[i] == w && !better(t, m_best[i])))
            continue;
        m_seen[i] = w;
        m_best[i] = t;
        const std::int64_t n = s.node;
        m_heap.push_back({Raise ? -t : t, std::int32_t(n), std::uint16_t(n % sx), std::uint16_t((n / sx) % m_nodes.y),
                          std::uint16_t(n / (sx * m_nodes.y))});
    }
    if (m_heap.empty())
        return true;
    std::make_heap(m_heap.begin(), m_heap.end(), cmp);
    const std::int64_t stride[3] = {1, sx, sx * m_nodes.y};
    while (!m_heap.empty()) {
        std::pop_heap(m_heap.begin(), m_heap.end(), cmp);
        const HeapEntry e = m_heap.back();
        m_heap.pop_back();
        const std::size_t j = std::size_t(e.node);
        const double v = Raise ? -e.key : e.key;
        if (m_done[j] == w || v != m_best[j])
            continue; // already final, or a stale entry superseded by a better one
        m_done[j] = w;
        if (isPinned(e.node))
            return false;
        recorder.note(e.node, u[j]);
        u[j][k] = float(v);
        const int c[3] = {e.x, e.y, e.z};
        for (int a = 0; a < 3; ++a) {
            for (int sign = -1; sign <= 1; sign += 2) {
                const int ca = c[a] + sign;
                if (ca < 0 || ca >= m_nodes[a])
                    continue;
                const std::int64_t nb = e.node + sign * stride[a];
                const std::size_t ni = std::size_t(nb);
                if (m_done[ni] == w)
                    continue;
                // Raise: u_nb >= u_j - slack(nb -> j); lower: u_nb <= u_j + slack(j -> nb).
                const double cand = Raise ? v - slack(nb, e.node, a, -sign, k) : v + slack(e.node, nb, a, sign, k);
                const double cur = m_seen[ni] == w ? m_best[ni] : double(u[ni][k]);
                if (!better(cand, cur))
                    continue;
                m_seen[ni] = w;
                m_best[ni] = cand;
                HeapEntry ne{Raise ? -cand : cand, std::int32_t(nb), e.x, e.y, e.z};
                (a == 0 ? ne.x : a == 1 ? ne.y : ne.z) = std::uint16_t(ca);
                m_heap.push_back(ne);
                std::push_heap(m_heap.begin(), m_heap.end(), cmp);
            }
        }
    }
    return true;
}

void ChainMail::relax(DisplacementField &field, const std::vector<std::int64_t> &nodes, const std::vector<std::uint8_t> &fixed,
                      int iterations, DeltaRecorder &recorder) const
{
    std::vector<glm::vec3> &u = field.mutableValues();
    const std::int64_t sx = m_nodes.x;
    const std::int64_t stride[3] = {1, sx, sx * m_nodes.y};
    const glm::dvec3 h = field.nodeSpacingMm();
    const glm::dvec3 wgt = 1.0 / (h * h); // the physical Laplacian's weights
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t idx = 0; idx < nodes.size(); ++idx) {
            const std::int64_t j = nodes[idx];
            if ((!fixed.empty() && fixed[idx]) || isPinned(j))
                continue;
            const int c[3] = {int(j % sx), int((j / sx) % m_nodes.y), int(j / stride[2])};
            glm::vec3 nu = u[std::size_t(j)];
            for (int k = 0; k < 3; ++k) {
                double sum = 0.0, wsum = 0.0, lo = -1e300, hi = 1e300;
                for (int a = 0; a < 3; ++a) {
                    for (int sign = -1; sign <= 1; sign += 2) {
                        if (c[a] + sign < 0 || c[a] + sign >= m_nodes[a])
                            continue;
                        const std::int64_t nb = j + sign * stride[a];
                        const double un = u[std::size_t(nb)][k];
                        sum += wgt[a] * un;
                        wsum += wgt[a];
                        hi = std::min(hi, un + slack(nb, j, a, -sign, k));
                        lo = std::max(lo, un - slack(j, nb, a, sign, k));
                    }
                }
                if (wsum > 0.0 && lo <= hi)
                    nu[k] = float(std::clamp(sum / wsum, lo, hi));
            }
            if (nu != u[std::size_t(j)]) {
                recorder.note(j, u[std::size_t(j)]);
                u[std::size_t(j)] = nu;
            }
        }
    }
    field.touch();
}

double ChainMail::maxViolationMm(const DisplacementField &field) const
{
    const std::vector<glm::vec3> &u = field.values();
    const std::int64_t sx = m_nodes.x;
    const std::int64_t stride[3] = {1, sx, sx * m_nodes.y};
    double worst = 0.0;
    for (int z = 0; z < m_nodes.z; ++z)
        for (int y = 0; y < m_nodes.y; ++y)
            for (int x = 0; x < m_nodes.x; ++x) {
                const int c[3] = {x, y, z};
                const std::int64_t i = field.nodeIndex(x, y, z);
                for (int a = 0; a < 3; ++a) {
                    if (c[a] + 1 >= m_nodes[a])
                        continue;
                    const std::int64_t j = i + stride[a];
                    for (int k = 0; k < 3; ++k) {
                        const double d = double(u[std::size_t(j)][k]) - double(u[std::size_t(i)][k]);
                        worst = std::max({worst, d - slack(i, j, a, +1, k), -d - slack(j, i, a, -1, k)});
                    }
                }
            }
    return worst;
}

} // namespace palpate
