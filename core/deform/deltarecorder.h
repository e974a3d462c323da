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
        m_nodes.push_back({node, before, before});
    }
    const std::vector<NodeDelta> &touched() const { return m_nodes; }
    // Puts every touched node back to its value before the operation.
    void restore(DisplacementField &field) const;
    // The nodes that really changed, with their new values, and their bounding node box.
    DeformationDelta finish(const DisplacementField &field);

private:
    std::vector<std::uint32_t> m_stamp;
    std::uint32_t m_op = 0;
    std::vector<NodeDelta> m_nodes;
};

} // namespace palpate
