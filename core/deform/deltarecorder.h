// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/deform/nodedelta.h"

#include <cstdint>
#include <vector>

namespace palpate {

// Collects the nodes an operation touches, each with its value before the first change, without a pass over
// the whole grid: a per-node stamp says whether the node is already in this operation's list.
class DeltaRecorder
{
public:
    void begin(std::int64_t nodeCount);
    void note(std::int64_t node, const glm::vec3 &before)
    {
        if (m_stamp[std::size_t(node)] == m_op)
            return;
        m_stamp[std::size_t(node)] = m_op;
        m_nodes.push_back({ node, before, before });
    }
    // Callers that change nodes also widen the dirty box (they know the node coordinates; finish() then need
    // not divide every index back into them). The box may hold nodes that ended up unchanged.
    void extendDirtyBox(const glm::ivec3 &lo, const glm::ivec3 &hi)
    {
        m_lo = glm::min(m_lo, lo);
        m_hi = glm::max(m_hi, hi);
    }
    const std::vector<NodeDelta> &touched() const { return m_nodes; }
    const glm::ivec3 &dirtyMin() const { return m_lo; }
    const glm::ivec3 &dirtyMax() const { return m_hi; }
    // Puts every touched node back to its value before the operation.
    void restore(DisplacementField &field) const;
    // The nodes that really changed, with their new values, and the dirty box the callers reported.
    DeformationDelta finish(const DisplacementField &field);

private:
    std::vector<std::uint32_t> m_stamp;
    std::uint32_t m_op = 0;
    std::vector<NodeDelta> m_nodes;
    glm::ivec3 m_lo { 0 }, m_hi { -1 };
};

} // namespace palpate
