// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmailparams.h"
#include "core/deform/deltarecorder.h"
#include "core/deform/displacementfield.h"

#include <cstdint>
#include <vector>

namespace palpate {

// 3D ChainMail (Gibson 1997) with per-node stiffness (Enhanced ChainMail, Schill 1998) on a DisplacementField.
//
// Each link limit is a bound on the difference of one displacement component between two neighbours,
//   u_to[k] - u_from[k] <= slack(from -> to, k)   (>= 0, from the physical limits and the two stiffnesses),
// so the three components decouple and each is a system of difference constraints. Moving seed nodes up to
// their targets and every other node the least it must is then the smallest consistent function above the
// targets, max_s (t_s - dist(node -> s)): a multi-source Dijkstra wave, ordered by value so a node is final
// when it leaves the queue, correct for any mix of stiffnesses, and local because a node that need not move
// stops the wave (the previous state already met every link). Lowering is the mirror image. Every node
// moves at most once per wave and every link holds afterwards (up to float rounding of the stored values).
//
// The same function is computed faster by sweeps: within a node box around the seeds, running max (min)
// passes forward and backward along x, then y, then z. For uniform stiffness the weighted-L1 path metric is
// separable and one round is exact; otherwise rounds repeat until nothing changes (a label-correcting solve
// of the same constraints), and after a bounded number of rounds the Dijkstra wave takes over. The box starts
// at the reach of the largest move through the softest links and grows wherever the wave touches its faces.
class ChainMail
{
public:
    struct Seed
    {
        std::int64_t node = 0;
        glm::vec3 target{0.0f}; // the displacement the node is moved to, mm
    };

    void configure(const glm::ivec3 &nodes, const glm::dvec3 &nodeSpacingMm, const ChainMailParams &params);
    const ChainMailParams &params() const { return m_params; }
    const glm::ivec3 &nodes() const { return m_nodes; }

    // Per-node stiffness 0..1 (empty: all 0) and pinned flags (empty: none), node order of the field.
    void setStiffness(std::vector<float> stiffness);
    void setPinned(std::vector<std::uint8_t> pinned);
    float stiffness(std::int64_t node) const { return m_stiffness.empty() ? 0.0f : m_stiffness[std::size_t(node)]; }
    bool isPinned(std::int64_t node) const { return !m_pinned.empty() && m_pinned[std::size_t(node)] != 0; }
    const std::vector<float> &stiffnessValues() const { return m_stiffness; }

    // How far component k of `to` may exceed that of `from`, where to = from + sign * e_axis.
    double slack(std::int64_t from, std::int64_t to, int axis, int sign, int component) const
    {
        return m_base[component][axis][sign > 0 ? 1 : 0] * (1.0 - 0.5 * (double(stiffness(from)) + double(stiffness(to))));
    }

    // Moves each seed's components towards its target (raising where the target is above, lowering where
    // below) and propagates. Changed nodes are noted in `recorder`. Returns false, with the field partly
    // changed (restore it from the recorder), when a pinned node would have had to move.
    bool solve(DisplacementField &field, const std::vector<Seed> &seeds, DeltaRecorder &recorder);

    // Gauss-Seidel smoothing of `nodes` toward the mean of their neighbours, each step clamped to what every
    // link of the node allows, so the constraints keep holding. Nodes flagged in `fixed` (same order as
    // `nodes`, may be empty) and pinned nodes stay.
    void relax(DisplacementField &field, const std::vector<std::int64_t> &nodes, const std::vector<std::uint8_t> &fixed,
               int iterations, DeltaRecorder &recorder) const;

    // The largest amount by which any link exceeds its limit, mm (0 when all hold). Whole grid; for tests.
    double maxViolationMm(const DisplacementField &field) const;

private:
    enum class SweepResult { Done, PinnedHit, NotConverged };
    template <bool Raise>
    SweepResult sweepWave(DisplacementField &field, int component, const std::vector<Seed> &seeds, DeltaRecorder &recorder);
    template <bool Raise>
    bool sweepBox(int component, const glm::ivec3 &lo, const glm::ivec3 &hi);
    template <bool Raise>
    bool wave(DisplacementField &field, int component, const std::vector<Seed> &seeds, DeltaRecorder &recorder);

    struct HeapEntry
    {
        double key;
        std::int32_t node;
        std::uint16_t x, y, z;
    };

    glm::ivec3 m_nodes{0};
    ChainMailParams m_params;
    double m_base[3][3][2] = {}; // [component][link axis][sign < 0, sign > 0], mm
    std::vector<float> m_stiffness;
    std::vector<std::uint8_t> m_pinned;

    // Scratch, valid for a node only when its stamp equals the current wave: no per-wave clearing.
    std::vector<std::uint32_t> m_seen;
    std::vector<std::uint32_t> m_done;
    std::vector<double> m_best;
    std::uint32_t m_wave = 0;
    std::vector<HeapEntry> m_heap;
    std::vector<glm::vec3> m_seedStart;
    bool m_uniform = true; // every node equally stiff: one round of axis sweeps is exact
    std::vector<float> m_box;       // the sweep's values over its node box (float, as stored: one rounding per link)
    std::vector<float> m_boxStiff;  // and the stiffness there, when not uniform
};

} // namespace palpate
