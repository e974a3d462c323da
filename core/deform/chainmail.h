// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmailparams.h"
#include "core/deform/deltarecorder.h"
#include "core/deform/displacementfield.h"

#include <algorithm>
#include <cstdint>
#include <vector>

namespace palpate {

// 3D ChainMail (Gibson 1997) with per-node material classes (void, soft, stiff, bone; in the spirit of Enhanced
// ChainMail, Schill 1998) on a DisplacementField.
//
// Each link limit is a bound on the difference of one displacement component between two neighbours,
//   u_to[k] - u_from[k] <= slack(from -> to, k)   (>= 0, the limit of the softer of the two nodes' classes),
// so the three components decouple and each is a system of difference constraints. Moving seed nodes up to
// their targets and every other node the least it must is then the smallest consistent function above the
// targets, max_s (t_s - dist(node -> s)): a multi-source Dijkstra wave, ordered by value so a node is final
// when it leaves the queue, correct for any mix of stiffnesses, and local because a node that need not move
// stops the wave (the previous state already met every link). Lowering is the mirror image. Every node
// moves at most once per wave and every link holds afterwards (up to float rounding of the stored values).
//
// For uniform stiffness the same function is computed faster by sweeps: within the node box the largest move can
// reach, running max (min) passes forward and backward along x, then y, then z; the weighted-L1 path metric is
// separable, so one round is exact. With mixed classes the wave alone runs: it visits only the nodes that move,
// where rounds of sweeps over a box (tried before) paid for the whole box many times over while paths wound
// around stiff tissue and bone (README, "Palpation").
//
// Saturation: a held node (pinned, on a face, anchored) the wave would move stops the seeds instead. The seeds
// are lowered to the envelope min over held p of (u_p + dist(p -> seed)), the most the links to the held nodes
// allow (a second wave, from the held nodes the first one reached), and the wave runs again: each seed goes as far
// as its tissue can follow and stays there, and nothing held moves.
class ChainMail
{
public:
    struct Seed
    {
        std::int64_t node = 0;
        glm::vec3 target { 0.0f }; // the displacement the node is moved to, mm
    };

    void configure(const glm::ivec3 &nodes, const glm::dvec3 &nodeSpacingMm, const ChainMailParams &params);
    const ChainMailParams &params() const { return m_params; }
    const glm::ivec3 &nodes() const { return m_nodes; }

    // Per-node class (empty: all soft) and pinned flags (empty: none), node order of the field.
    void setClasses(std::vector<TissueClass> classes);
    void setPinned(std::vector<std::uint8_t> pinned);
    // Nodes whose own value is tissue (empty: all): on a box face these stay whole, the others slide along it.
    void setSolid(std::vector<std::uint8_t> solid) { m_solid = std::move(solid); }
    TissueClass tissueClass(std::int64_t node) const
    {
        return m_class.empty() ? TissueClass::Soft : m_class[std::size_t(node)];
    }
    const std::vector<TissueClass> &classes() const { return m_class; }
    // Anchoring for the next operations: every tissue node whose rest position (box mm) lies farther than
    // radiusMm from centre is pinned too (air is not: it may give way anywhere, up to the pinned box faces). A
    // radius <= 0 turns it off.
    void setAnchor(const glm::dvec3 &centreBoxMm, double radiusMm);
    // Whether any component of the node is held: by a pin, on a pinned box face (ChainMailParams::pinBorder), or
    // anchored. A face node that is not itself tissue (air, or air within a node of tissue) holds only the
    // component normal to the face: it slides along the box faces, which stay where they are as a boundary
    // (nothing crosses them), while tissue on a face stays whole.
    bool isPinned(std::int64_t node) const
    {
        const std::int64_t sx = m_nodes.x, sxy = sx * m_nodes.y;
        const int x = int(node % sx), y = int((node / sx) % m_nodes.y), z = int(node / sxy);
        return (!m_pinned.empty() && m_pinned[std::size_t(node)] != 0) || (m_params.pinBorder && onFace(x, y, z))
            || (m_anchorR2 > 0.0 && tissueClass(node) != TissueClass::Void && isAnchored(x, y, z));
    }
    // Whether component k of the node is held.
    bool isPinnedAt(std::size_t node, int x, int y, int z, int k) const
    {
        if (!m_pinned.empty() && m_pinned[node] != 0)
            return true;
        const bool isVoid = !m_class.empty() && m_class[node] == TissueClass::Void;
        if (m_params.pinBorder && onFace(x, y, z)) {
            const int c = k == 0 ? x : k == 1 ? y : z;
            const bool solid = m_solid.empty() ? !isVoid : m_solid[node] != 0;
            if (solid || c == 0 || c == m_nodes[k] - 1)
                return true;
        }
        return m_anchorR2 > 0.0 && !isVoid && isAnchored(x, y, z);
    }

    // How far component k of `to` may exceed that of `from`, where to = from + sign * e_axis.
    double slack(std::int64_t from, std::int64_t to, int axis, int sign, int component) const
    {
        // A link takes the limits of its softer end (tissueclass.h).
        const std::size_t c = std::min(std::size_t(tissueClass(from)), std::size_t(tissueClass(to)));
        return m_h[axis] * m_lim[c][kindOf(axis, sign, component)];
    }

    // Moves each seed's components towards its target (raising where the target is above, lowering where
    // below) and propagates. Where a held node (pinned, on a face, anchored) would have to move, the seeds stop
    // short: each goes as far as the links to the held nodes allow (saturation). Changed nodes are noted in
    // `recorder`. Returns false, with the field partly changed (restore it from the recorder), only in the rare
    // case that this limit could not be found.
    bool solve(DisplacementField &field, const std::vector<Seed> &seeds, DeltaRecorder &recorder);

    // Gauss-Seidel smoothing of `nodes` toward the mean of their neighbours (tissue nodes average over tissue
    // neighbours only: air pulls on nothing), each step clamped to what every link of the node allows, so the
    // constraints keep holding. Nodes flagged in `fixed` (same order as `nodes`, may be empty) and pinned
    // nodes stay.
    void relax(DisplacementField &field, const std::vector<std::int64_t> &nodes, const std::vector<std::uint8_t> &fixed,
        int iterations, DeltaRecorder &recorder) const;

    // The largest amount by which any link exceeds its limit, mm (0 when all hold). Whole grid; for tests.
    double maxViolationMm(const DisplacementField &field) const;

private:
    // 0 compression, 1 stretch, 2 shear: which limit a link along `axis` towards `sign` puts on `component`.
    static int kindOf(int axis, int sign, int component) { return component != axis ? 2 : sign > 0 ? 1 : 0; }
    bool isAnchored(int x, int y, int z) const
    {
        const glm::dvec3 d = glm::dvec3(x, y, z) * m_h - m_anchorCentre;
        return glm::dot(d, d) > m_anchorR2;
    }
    bool onFace(int x, int y, int z) const
    {
        return x == 0 || y == 0 || z == 0 || x == m_nodes.x - 1 || y == m_nodes.y - 1 || z == m_nodes.z - 1;
    }
    void updateBase();

    enum class SweepResult { Done, PinnedHit };
    template<bool Raise>
    SweepResult sweepWave(
        DisplacementField &field, int component, const std::vector<Seed> &seeds, DeltaRecorder &recorder);
    template<bool Raise> void sweepBox(int component, const glm::ivec3 &lo, const glm::ivec3 &hi);
    struct Violation
    {
        std::int64_t node;
        double value; // the held node's value
    };
    // The wave from the seeds. A held node it reaches fails it at once; or, with `violations`, is noted there and
    // stops the wave on that path, and the wave writes nothing: its final nodes go to m_pending (the values
    // in their keys) for the caller to write when no held node was reached. (Deferring the writes changes nothing:
    // the wave reads the field only at nodes it has not reached yet.)
    template<bool Raise>
    bool wave(DisplacementField &field, int component, const std::vector<Seed> &seeds, DeltaRecorder &recorder,
        std::vector<Violation> *violations = nullptr);
    // The wave, with each seed lowered (raised) where held nodes would have to move, to the most they allow:
    // tissue goes as far as its links let it and stays there. False only if it still reaches a held node.
    template<bool Raise>
    bool limitedWave(DisplacementField &field, int component, const std::vector<Seed> &seeds, DeltaRecorder &recorder);
    // Into m_best (stamped m_done == m_wave): the bound the violated held nodes put on each node of `region`.
    template<bool Raise> bool envelope(int component, std::uint32_t region);

    struct HeapEntry
    {
        double key;
        std::int32_t node;
        std::uint16_t x, y, z;
    };

    glm::ivec3 m_nodes { 0 };
    ChainMailParams m_params;
    double m_base[3][3][2] = {}; // uniform class: [component][link axis][sign < 0, sign > 0], mm
    double m_lim[tissueClassCount][3] = {}; // [class][compression, stretch, shear], fractions
    glm::dvec3 m_h { 1.0 };
    std::vector<TissueClass> m_class;
    std::vector<std::uint8_t> m_pinned;
    std::vector<std::uint8_t> m_solid;
    glm::dvec3 m_anchorCentre { 0.0 };
    double m_anchorR2 = 0.0;

    // Scratch, valid for a node only when its stamp equals the current wave: no per-wave clearing.
    std::vector<std::uint32_t> m_seen;
    std::vector<std::uint32_t> m_done;
    std::vector<double> m_best;
    std::uint32_t m_wave = 0;
    std::vector<HeapEntry> m_heap;
    std::vector<glm::vec3> m_seedStart;
    std::vector<Violation> m_violations;
    std::vector<HeapEntry> m_pending;
    std::vector<Seed> m_limited;
    bool m_uniform = true; // every node of one class: the axis sweeps are exact in one round
    TissueClass m_uniformClass = TissueClass::Soft;
    std::vector<float> m_box; // the sweep's values over its node box (float, as stored: one rounding per link)
};

} // namespace palpate
