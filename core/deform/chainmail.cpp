// SPDX-License-Identifier: MIT
#include "core/deform/chainmail.h"

#include <QtGlobal>

#include <algorithm>
#include <climits>
#include <cmath>

namespace palpate {

void ChainMail::configure(const glm::ivec3 &nodes, const glm::dvec3 &nodeSpacingMm, const ChainMailParams &params)
{
    m_nodes = nodes;
    m_params = params;
    m_h = nodeSpacingMm;
    for (int c = 0; c < tissueClassCount; ++c) {
        const LinkLimits &l = params.tissue[std::size_t(c)];
        m_lim[c][0] = l.compression;
        m_lim[c][1] = l.stretch;
        m_lim[c][2] = l.shear;
    }
    const std::size_t n = std::size_t(nodes.x) * std::size_t(nodes.y) * std::size_t(nodes.z);
    if (m_solid.size() != n)
        m_solid.clear();
    if (m_class.size() != n)
        m_class.clear();
    if (m_pinned.size() != n)
        m_pinned.clear();
    m_seen.assign(n, 0u);
    m_done.assign(n, 0u);
    m_best.assign(n, 0.0);
    m_wave = 0;
    setClasses(std::move(m_class));
}

void ChainMail::setClasses(std::vector<TissueClass> classes)
{
    m_class = std::move(classes);
    m_uniformClass = m_class.empty() ? TissueClass::Soft : m_class.front();
    m_uniform = std::all_of(m_class.begin(), m_class.end(), [&](TissueClass c) { return c == m_uniformClass; });
    updateBase();
}

void ChainMail::updateBase()
{
    for (int k = 0; k < 3; ++k)
        for (int a = 0; a < 3; ++a)
            for (int s = 0; s < 2; ++s)
                m_base[k][a][s] = m_h[a] * m_lim[std::size_t(m_uniformClass)][kindOf(a, s ? 1 : -1, k)];
}

void ChainMail::setPinned(std::vector<std::uint8_t> pinned)
{
    m_pinned = std::move(pinned);
}

void ChainMail::setAnchor(const glm::dvec3 &centreBoxMm, double radiusMm)
{
    m_anchorCentre = centreBoxMm;
    m_anchorR2 = radiusMm > 0.0 && std::isfinite(radiusMm) ? radiusMm * radiusMm : 0.0;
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
        ok = (m_uniform && sweepWave<true>(field, k, seeds, recorder) == SweepResult::Done)
            || limitedWave<true>(field, k, seeds, recorder);
        if (!ok)
            break;
        ok = (m_uniform && sweepWave<false>(field, k, seeds, recorder) == SweepResult::Done)
            || limitedWave<false>(field, k, seeds, recorder);
    }
    field.touch(recorder.dirtyMin(), recorder.dirtyMax());
    return ok;
}

template<bool Raise>
bool ChainMail::limitedWave(DisplacementField &field, int k, const std::vector<Seed> &seeds, DeltaRecorder &recorder)
{
    m_violations.clear();
    m_pending.clear();
    std::vector<glm::vec3> &u = field.mutableValues();
    if (wave<Raise>(field, k, seeds, recorder, &m_violations)) {
        for (const HeapEntry &e : m_pending) {
            recorder.note(e.node, u[std::size_t(e.node)]);
            recorder.extendDirtyBox(glm::ivec3(e.x, e.y, e.z), glm::ivec3(e.x, e.y, e.z));
            u[std::size_t(e.node)][k] = float(Raise ? -e.key : e.key);
        }
        return true;
    }
    // Held nodes would move. Lower each seed to the most they allow, the envelope min over held p of
    // (u_p + dist(p -> seed)): raised no further, no path from it lifts a held node. (The first wave wrote nothing:
    // neither the field nor the recorder, so the relaxation afterwards covers only what really moves.)
    const std::uint32_t region = m_wave;
    if (!envelope<Raise>(k, region))
        return false;
    const std::uint32_t env = m_wave;
    // Below the envelope by a margin far above double rounding, so the held nodes see no move at all.
    constexpr double margin = 1e-4;
    m_limited = seeds;
    for (std::size_t si = 0; si < seeds.size(); ++si) {
        const std::size_t n = std::size_t(seeds[si].node);
        if (m_done[n] != env)
            continue;
        const double start = m_seedStart[si][k];
        const double t = m_limited[si].target[k];
        if (Raise && t > start)
            m_limited[si].target[k] = float(std::max(start, std::min(t, m_best[n] - margin)));
        else if (!Raise && t < start)
            m_limited[si].target[k] = float(std::min(start, std::max(t, m_best[n] + margin)));
    }
    return wave<Raise>(field, k, m_limited, recorder, nullptr);
}

template<bool Raise> bool ChainMail::envelope(int k, std::uint32_t region)
{
    // The mirror of wave(): from the held nodes a raise would have moved, at their values, through the nodes that
    // raise reached (a path that leaves them cannot lift a held node: the field before already met every link).
    auto better = [](double cand, double cur) { return Raise ? cand < cur : cand > cur; };
    auto cmp = [](const HeapEntry &x, const HeapEntry &y) { return x.key > y.key; };
    if (++m_wave == 0)
        return false; // the stamps wrapped: the caller falls back to scaling the whole operation
    const std::uint32_t w = m_wave;
    m_heap.clear();
    const std::int64_t sx = m_nodes.x;
    for (const Violation &p : m_violations) {
        const std::size_t i = std::size_t(p.node);
        if (m_seen[i] == w && !better(p.value, m_best[i]))
            continue;
        m_seen[i] = w;
        m_best[i] = p.value;
        m_heap.push_back({ Raise ? p.value : -p.value, std::int32_t(p.node), std::uint16_t(p.node % sx),
            std::uint16_t((p.node / sx) % m_nodes.y), std::uint16_t(p.node / (sx * m_nodes.y)) });
    }
    std::make_heap(m_heap.begin(), m_heap.end(), cmp);
    const std::int64_t stride[3] = { 1, sx, sx * m_nodes.y };
    while (!m_heap.empty()) {
        std::pop_heap(m_heap.begin(), m_heap.end(), cmp);
        const HeapEntry e = m_heap.back();
        m_heap.pop_back();
        const std::size_t j = std::size_t(e.node);
        const double v = Raise ? e.key : -e.key;
        if (m_done[j] == w || v != m_best[j])
            continue;
        m_done[j] = w;
        const int c[3] = { e.x, e.y, e.z };
        for (int a = 0; a < 3; ++a) {
            for (int sign = -1; sign <= 1; sign += 2) {
                const int ca = c[a] + sign;
                if (ca < 0 || ca >= m_nodes[a])
                    continue;
                const std::int64_t nb = e.node + sign * stride[a];
                const std::size_t ni = std::size_t(nb);
                if (m_done[ni] != region)
                    continue; // final here already, or not reached by the raise
                // Raise: u_nb <= u_j + slack(j -> nb) bounds nb from above; lower: the mirror.
                const double cand = Raise ? v + slack(e.node, nb, a, sign, k) : v - slack(nb, e.node, a, -sign, k);
                if (m_seen[ni] == w && !better(cand, m_best[ni]))
                    continue;
                m_seen[ni] = w;
                m_best[ni] = cand;
                HeapEntry ne { Raise ? cand : -cand, std::int32_t(nb), e.x, e.y, e.z };
                (a == 0 ? ne.x : a == 1 ? ne.y : ne.z) = std::uint16_t(ca);
                m_heap.push_back(ne);
                std::push_heap(m_heap.begin(), m_heap.end(), cmp);
            }
        }
    }
    return true;
}

template<bool Raise> void ChainMail::sweepBox(int k, const glm::ivec3 &lo, const glm::ivec3 &hi)
{
    const glm::ivec3 B = hi - lo + 1;
    const std::int64_t bs[3] = { 1, B.x, std::int64_t(B.x) * B.y };
    float *V = m_box.data();
    // One step of the running max (min): dst = max(dst, src - w), over n contiguous values when the link
    // runs along y or z (so it vectorises), or one value along x.
    auto step = [](float *dst, const float *src, std::int64_t n, float w) {
        for (std::int64_t j = 0; j < n; ++j) {
            const float cand = Raise ? src[j] - w : src[j] + w;
            dst[j] = Raise ? std::max(dst[j], cand) : std::min(dst[j], cand);
        }
    };
    for (int a = 0; a < 3; ++a) {
        if (B[a] < 2)
            continue;
        // Forward (from i-1 to i) and backward (from i+1 to i) link slacks; see wave() for the directions:
        // forward steps go from i-1 to i, the link's far node is i, so raising checks its compression (sign -1
        // from i's side) and lowering its stretch; backward steps the mirror.
        const float wf = float(Raise ? m_base[k][a][0] : m_base[k][a][1]);
        const float wb = float(Raise ? m_base[k][a][1] : m_base[k][a][0]);
        if (a == 0) {
            // Each row is a dependency chain (max after subtract); run eight rows side by side so the chains
            // overlap instead of waiting on each other.
            constexpr int lanes = 8;
            const std::int64_t rows = std::int64_t(B.y) * B.z;
            std::int64_t r = 0;
            for (; r + lanes <= rows; r += lanes) {
                float *line = V + r * B.x;
                for (int i = 1; i < B.x; ++i)
                    for (int l = 0; l < lanes; ++l) {
                        float *p = line + l * B.x + i;
                        *p = Raise ? std::max(*p, p[-1] - wf) : std::min(*p, p[-1] + wf);
                    }
                for (int i = B.x - 2; i >= 0; --i)
                    for (int l = 0; l < lanes; ++l) {
                        float *p = line + l * B.x + i;
                        *p = Raise ? std::max(*p, p[1] - wb) : std::min(*p, p[1] + wb);
                    }
            }
            for (; r < rows; ++r) {
                float *line = V + r * B.x;
                for (int i = 1; i < B.x; ++i)
                    step(line + i, line + i - 1, 1, wf);
                for (int i = B.x - 2; i >= 0; --i)
                    step(line + i, line + i + 1, 1, wb);
            }
            continue;
        }
        // Along y: rows of B.x values, per z; along z: planes of B.x*B.y values.
        const std::int64_t run = a == 1 ? B.x : bs[2];
        const int outer = a == 1 ? B.z : 1;
        const std::int64_t st = bs[a];
        for (int o = 0; o < outer; ++o) {
            float *base = V + (a == 1 ? o * bs[2] : 0);
            for (int i = 1; i < B[a]; ++i)
                step(base + i * st, base + (i - 1) * st, run, wf);
            for (int i = B[a] - 2; i >= 0; --i)
                step(base + i * st, base + (i + 1) * st, run, wb);
        }
    }
}

template<bool Raise>
ChainMail::SweepResult ChainMail::sweepWave(
    DisplacementField &field, int k, const std::vector<Seed> &seeds, DeltaRecorder &recorder)
{
    std::vector<glm::vec3> &u = field.mutableValues();
    auto better = [](double cand, double cur) { return Raise ? cand > cur : cand < cur; };
    const std::int64_t sx = m_nodes.x, sxy = std::int64_t(m_nodes.x) * m_nodes.y;
    auto coords = [&](std::int64_t i) { return glm::ivec3(int(i % sx), int((i / sx) % m_nodes.y), int(i / sxy)); };
    glm::ivec3 slo(INT_MAX), shi(-1);
    double maxMove = 0.0;
    bool any = false;
    for (std::size_t si = 0; si < seeds.size(); ++si) {
        const double t = seeds[si].target[k];
        const double cur = u[std::size_t(seeds[si].node)][k];
        if (!better(t, m_seedStart[si][k]) || !better(t, cur))
            continue;
        any = true;
        const glm::ivec3 c = coords(seeds[si].node);
        slo = glm::min(slo, c);
        shi = glm::max(shi, c);
        maxMove = std::max(maxMove, std::abs(t - cur));
    }
    if (!any)
        return SweepResult::Done;
    // The box the move can reach through the links (the face check below only guards against rounding).
    glm::ivec3 lo, hi;
    for (int a = 0; a < 3; ++a) {
        const double wHigh = Raise ? m_base[k][a][0] : m_base[k][a][1];
        const double wLow = Raise ? m_base[k][a][1] : m_base[k][a][0];
        // Reach in nodes, clamped before the int conversion (a near-zero slack would overflow it).
        auto reach = [&](double w) { return int(std::min(std::ceil(maxMove / w), double(m_nodes[a]))); };
        lo[a] = wLow > 0.0 ? std::max(0, slo[a] - reach(wLow) - 1) : 0;
        hi[a] = wHigh > 0.0 ? std::min(m_nodes[a] - 1, shi[a] + reach(wHigh) + 1) : m_nodes[a] - 1;
    }
    glm::ivec3 B;
    std::int64_t bs[3];
    auto global = [&](int x, int y, int z) { return std::size_t((lo.x + x) + sx * (lo.y + y) + sxy * (lo.z + z)); };
    for (;;) {
        B = hi - lo + 1;
        bs[0] = 1;
        bs[1] = B.x;
        bs[2] = std::int64_t(B.x) * B.y;
        m_box.resize(std::size_t(bs[2] * B.z));
        std::size_t b = 0;
        for (int z = 0; z < B.z; ++z)
            for (int y = 0; y < B.y; ++y) {
                const std::size_t g0 = global(0, y, z);
                for (int x = 0; x < B.x; ++x, ++b) {
                    m_box[b] = u[g0 + std::size_t(x)][k];
                }
            }
        for (std::size_t si = 0; si < seeds.size(); ++si) {
            const double t = seeds[si].target[k];
            if (!better(t, m_seedStart[si][k]))
                continue;
            const glm::ivec3 c = coords(seeds[si].node) - lo;
            float &v = m_box[std::size_t(c.x + bs[1] * c.y + bs[2] * c.z)];
            if (better(t, v))
                v = float(t);
        }
        sweepBox<Raise>(k, lo, hi);
        // Grow the box past any face (inside the grid) where the wave arrived: it may go on beyond.
        bool grow = false;
        for (int a = 0; a < 3; ++a) {
            const int b1 = (a + 1) % 3, b2 = (a + 2) % 3;
            for (int side = 0; side < 2; ++side) {
                if (side == 0 ? lo[a] == 0 : hi[a] == m_nodes[a] - 1)
                    continue;
                const int fa = side == 0 ? 0 : B[a] - 1;
                bool touched = false;
                for (int j2 = 0; j2 < B[b2] && !touched; ++j2)
                    for (int j1 = 0; j1 < B[b1] && !touched; ++j1) {
                        glm::ivec3 c;
                        c[a] = fa;
                        c[b1] = j1;
                        c[b2] = j2;
                        touched = m_box[std::size_t(c.x + bs[1] * c.y + bs[2] * c.z)] != u[global(c.x, c.y, c.z)][k];
                    }
                if (!touched)
                    continue;
                grow = true;
                const int step = std::max(4, B[a]);
                if (side == 0)
                    lo[a] = std::max(0, lo[a] - step);
                else
                    hi[a] = std::min(m_nodes[a] - 1, hi[a] + step);
            }
        }
        if (!grow)
            break;
    }
    // A held node that would move: write nothing, so that the wave can limit the seeds from an unchanged field.
    std::size_t b = 0;
    for (int z = 0; z < B.z; ++z)
        for (int y = 0; y < B.y; ++y) {
            const std::size_t g0 = global(0, y, z);
            for (int x = 0; x < B.x; ++x, ++b)
                if (m_box[b] != u[g0 + std::size_t(x)][k]
                    && isPinnedAt(g0 + std::size_t(x), lo.x + x, lo.y + y, lo.z + z, k))
                    return SweepResult::PinnedHit;
        }
    b = 0;
    glm::ivec3 dlo(INT_MAX), dhi(-1);
    for (int z = 0; z < B.z; ++z)
        for (int y = 0; y < B.y; ++y) {
            const std::size_t g0 = global(0, y, z);
            for (int x = 0; x < B.x; ++x, ++b) {
                const std::size_t g = g0 + std::size_t(x);
                const float nv = m_box[b];
                if (nv == u[g][k])
                    continue;
                recorder.note(std::int64_t(g), u[g]);
                u[g][k] = nv;
                dlo = glm::min(dlo, glm::ivec3(x, y, z));
                dhi = glm::max(dhi, glm::ivec3(x, y, z));
            }
        }
    if (dhi.x >= 0)
        recorder.extendDirtyBox(dlo + lo, dhi + lo);
    return SweepResult::Done;
}

template<bool Raise>
bool ChainMail::wave(DisplacementField &field, int k, const std::vector<Seed> &seeds, DeltaRecorder &recorder,
    std::vector<Violation> *violations)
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
        m_heap.push_back({ Raise ? -t : t, std::int32_t(n), std::uint16_t(n % sx), std::uint16_t((n / sx) % m_nodes.y),
            std::uint16_t(n / (sx * m_nodes.y)) });
    }
    if (m_heap.empty())
        return true;
    std::make_heap(m_heap.begin(), m_heap.end(), cmp);
    const std::int64_t stride[3] = { 1, sx, sx * m_nodes.y };
    while (!m_heap.empty()) {
        std::pop_heap(m_heap.begin(), m_heap.end(), cmp);
        const HeapEntry e = m_heap.back();
        m_heap.pop_back();
        const std::size_t j = std::size_t(e.node);
        const double v = Raise ? -e.key : e.key;
        if (m_done[j] == w || v != m_best[j])
            continue; // already final, or a stale entry superseded by a better one
        m_done[j] = w;
        if (isPinnedAt(j, e.x, e.y, e.z, k)) {
            if (!violations)
                return false;
            violations->push_back({ e.node, double(u[j][k]) }); // it holds: the wave goes no further here
            continue;
        }
        if (violations) {
            m_pending.push_back(e); // written by the caller if no held node is reached
        } else {
            recorder.note(e.node, u[j]);
            recorder.extendDirtyBox(glm::ivec3(e.x, e.y, e.z), glm::ivec3(e.x, e.y, e.z));
            u[j][k] = float(v);
        }
        const int c[3] = { e.x, e.y, e.z };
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
                HeapEntry ne { Raise ? -cand : cand, std::int32_t(nb), e.x, e.y, e.z };
                (a == 0 ? ne.x : a == 1 ? ne.y : ne.z) = std::uint16_t(ca);
                m_heap.push_back(ne);
                std::push_heap(m_heap.begin(), m_heap.end(), cmp);
            }
        }
    }
    return !violations || violations->empty();
}

void ChainMail::relax(DisplacementField &field, const std::vector<std::int64_t> &nodes,
    const std::vector<std::uint8_t> &fixed, int iterations, DeltaRecorder &recorder) const
{
    std::vector<glm::vec3> &u = field.mutableValues();
    const std::int64_t sx = m_nodes.x;
    const std::int64_t stride[3] = { 1, sx, sx * m_nodes.y };
    const glm::dvec3 h = field.nodeSpacingMm();
    const glm::dvec3 wgt = 1.0 / (h * h); // the physical Laplacian's weights
    for (int it = 0; it < iterations; ++it) {
        for (std::size_t idx = 0; idx < nodes.size(); ++idx) {
            const std::int64_t j = nodes[idx];
            if (!fixed.empty() && fixed[idx])
                continue;
            const int c[3] = { int(j % sx), int((j / sx) % m_nodes.y), int(j / stride[2]) };
            const bool tissueOnly = tissueClass(j) != TissueClass::Void;
            glm::vec3 nu = u[std::size_t(j)];
            for (int k = 0; k < 3; ++k) {
                if (isPinnedAt(std::size_t(j), c[0], c[1], c[2], k))
                    continue;
                double sum = 0.0, wsum = 0.0, lo = -1e300, hi = 1e300;
                for (int a = 0; a < 3; ++a) {
                    for (int sign = -1; sign <= 1; sign += 2) {
                        if (c[a] + sign < 0 || c[a] + sign >= m_nodes[a])
                            continue;
                        const std::int64_t nb = j + sign * stride[a];
                        const double un = u[std::size_t(nb)][k];
                        if (!tissueOnly || tissueClass(nb) != TissueClass::Void) {
                            sum += wgt[a] * un;
                            wsum += wgt[a];
                        }
                        hi = std::min(hi, un + slack(nb, j, a, -sign, k));
                        lo = std::max(lo, un - slack(j, nb, a, sign, k));
                    }
                }
                if (wsum > 0.0 && lo <= hi)
                    nu[k] = float(std::clamp(sum / wsum, lo, hi));
            }
            if (nu != u[std::size_t(j)]) {
                recorder.note(j, u[std::size_t(j)]);
                recorder.extendDirtyBox(glm::ivec3(c[0], c[1], c[2]), glm::ivec3(c[0], c[1], c[2]));
                u[std::size_t(j)] = nu;
            }
        }
    }
    field.touch(recorder.dirtyMin(), recorder.dirtyMax());
}

double ChainMail::maxViolationMm(const DisplacementField &field) const
{
    const std::vector<glm::vec3> &u = field.values();
    const std::int64_t sx = m_nodes.x;
    const std::int64_t stride[3] = { 1, sx, sx * m_nodes.y };
    double worst = 0.0;
    for (int z = 0; z < m_nodes.z; ++z)
        for (int y = 0; y < m_nodes.y; ++y)
            for (int x = 0; x < m_nodes.x; ++x) {
                const int c[3] = { x, y, z };
                const std::int64_t i = field.nodeIndex(x, y, z);
                for (int a = 0; a < 3; ++a) {
                    if (c[a] + 1 >= m_nodes[a])
                        continue;
                    const std::int64_t j = i + stride[a];
                    for (int k = 0; k < 3; ++k) {
                        const double d = double(u[std::size_t(j)][k]) - double(u[std::size_t(i)][k]);
                        worst = std::max({ worst, d - slack(i, j, a, +1, k), -d - slack(j, i, a, -1, k) });
                    }
                }
            }
    return worst;
}

} // namespace palpate
