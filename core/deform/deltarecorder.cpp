// SPDX-License-Identifier: MIT
#include "core/deform/deltarecorder.h"

#include <algorithm>
#include <limits>

namespace palpate {

void DeltaRecorder::begin(std::int64_t nodeCount)
{
    if (std::int64_t(m_stamp.size()) != nodeCount) {
        m_stamp.assign(std::size_t(nodeCount), 0u);
        m_op = 0;
    }
    if (++m_op == 0) { // wrapped: old stamps could alias the new operation
        std::fill(m_stamp.begin(), m_stamp.end(), 0u);
        m_op = 1;
    }
    m_nodes.clear();
    if (m_nodes.capacity() == 0) // the last delta took the buffer: start at its size rather than doubling up
        m_nodes.reserve(m_lastSize);
    m_lo = glm::ivec3(std::numeric_limits<int>::max());
    m_hi = glm::ivec3(-1);
}

void DeltaRecorder::restore(DisplacementField &field) const
{
    std::vector<glm::vec3> &u = field.mutableValues();
    for (const NodeDelta &d : m_nodes)
        u[std::size_t(d.node)] = d.before;
}

DeformationDelta DeltaRecorder::finish(const DisplacementField &field)
{
    DeformationDelta delta;
    // Compact in place and hand the buffer over: a delta can hold the whole grid, and copying it costs more
    // than the ChainMail wave that made it.
    std::size_t kept = 0;
    for (NodeDelta &d : m_nodes) {
        d.after = field.at(d.node);
        if (d.after == d.before)
            continue;
        m_nodes[kept++] = d;
    }
    m_nodes.resize(kept);
    m_lastSize = kept;
    delta.nodes.swap(m_nodes);
    if (kept > 0) {
        delta.dirtyMin = glm::clamp(m_lo, glm::ivec3(0), field.nodes() - 1);
        delta.dirtyMax = glm::clamp(m_hi, glm::ivec3(0), field.nodes() - 1);
    }
    m_nodes = {};
    return delta;
}

} // namespace palpate
