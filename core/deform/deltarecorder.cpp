// SPDX-License-Identifier: MIT
#include "core/deform/deltarecorder.h"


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
    const glm::ivec3 n = field.nodes();
    glm::ivec3 lo(n), hi(-1);
    // Compact in place and copy once at the exact size: a delta can hold the whole grid, and growing it by
    // doubling costs more than the ChainMail wave that made it.
    std::size_t kept = 0;
    for (NodeDelta &d : m_nodes) {
        d.after = field.at(d.node);
        if (d.after == d.before)
            continue;
        const int a = int(d.node % n.x);
        const int b = int((d.node / n.x) % n.y);
        const int c = int(d.node / (std::int64_t(n.x) * n.y));
        lo = glm::min(lo, glm::ivec3(a, b, c));
        hi = glm::max(hi, glm::ivec3(a, b, c));
        m_nodes[kept++] = d;
    }
    delta.nodes.assign(m_nodes.begin(), m_nodes.begin() + std::ptrdiff_t(kept));
    if (kept > 0) {
        delta.dirtyMin = lo;
        delta.dirtyMax = hi;
    }
    m_nodes.clear();
    return delta;
}

} // namespace palpate
