// SPDX-License-Identifier: MIT
#include "core/deform/deltarecorder.h"

#include <algorithm>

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
    for (NodeDelta &d : m_nodes) {
        d.after = field.at(d.node);
        if (d.after == d.before)
            continue;
        const int a = int(d.node % n.x);
        const int b = int((d.node / n.x) % n.y);
        const int c = int(d.node / (std::int64_t(n.x) * n.y));
        lo = glm::min(lo, glm::ivec3(a, b, c));
        hi = glm::max(hi, glm::ivec3(a, b, c));
        delta.nodes.push_back(d);
    }
    std::sort(delta.nodes.begin(), delta.nodes.end(), [](const NodeDelta &x, const NodeDelta &y) { return x.node < y.node; });
    if (!delta.nodes.empty()) {
        delta.dirtyMin = lo;
        delta.dirtyMax = hi;
    }
    m_nodes.clear();
    return delta;
}

} // namespace palpate
