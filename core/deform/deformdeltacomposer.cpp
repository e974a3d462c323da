// SPDX-License-Identifier: MIT
#include "core/deform/deformdeltacomposer.h"

#include <algorithm>
#include <cstring>

namespace palpate {

namespace {
bool sameBits(const glm::vec3 &a, const glm::vec3 &b)
{
    // Bit identity, not ==: undo must give back -0.0f as -0.0f.
    return std::memcmp(&a, &b, sizeof(glm::vec3)) == 0;
}
} // namespace

void DeformDeltaComposer::begin(const glm::ivec3 &nodes)
{
    const std::size_t count
        = std::size_t(std::max(0, nodes.x)) * std::size_t(std::max(0, nodes.y)) * std::size_t(std::max(0, nodes.z));
    if (m_slot.size() != count) {
        m_slot.assign(count, 0);
    } else {
        for (const NodeDelta &d : m_changes)
            m_slot[std::size_t(d.node)] = 0;
    }
    m_nodes = nodes;
    m_changes.clear();
    m_strokes.clear();
}

void DeformDeltaComposer::record(std::int64_t node, const glm::vec3 &before, const glm::vec3 &after)
{
    if (node < 0 || std::size_t(node) >= m_slot.size())
        return;
    std::int32_t &slot = m_slot[std::size_t(node)];
    if (slot == 0) {
        m_changes.push_back({ node, before, after });
        slot = std::int32_t(m_changes.size());
    } else {
        m_changes[std::size_t(slot - 1)].after = after;
    }
}

void DeformDeltaComposer::add(const DeformationDelta &delta)
{
    for (const NodeDelta &d : delta.nodes)
        record(d.node, d.before, d.after);
    if (delta.hasStroke)
        m_strokes.push_back(delta.stroke);
}

void DeformDeltaComposer::addReverted(const DeformationDelta &delta)
{
    // The engine sets the nodes back in list order; a node listed twice ends at its first `before`.
    for (auto it = delta.nodes.rbegin(); it != delta.nodes.rend(); ++it)
        record(it->node, it->after, it->before);
    if (delta.hasStroke && !m_strokes.empty() && m_strokes.back() == delta.stroke)
        m_strokes.pop_back(); // as StrokeLog::removeLast does
}

std::vector<std::int64_t> DeformDeltaComposer::touchedNodes() const
{
    std::vector<std::int64_t> out;
    out.reserve(m_changes.size());
    for (const NodeDelta &d : m_changes)
        out.push_back(d.node);
    return out;
}

bool DeformDeltaComposer::changed() const
{
    return std::any_of(
        m_changes.begin(), m_changes.end(), [](const NodeDelta &d) { return !sameBits(d.before, d.after); });
}

DeformationDelta DeformDeltaComposer::result() const
{
    DeformationDelta out;
    glm::ivec3 lo(m_nodes), hi(-1);
    for (const NodeDelta &d : m_changes) {
        if (sameBits(d.before, d.after))
            continue;
        out.nodes.push_back(d);
        const std::int64_t nx = m_nodes.x, nxy = std::int64_t(m_nodes.x) * m_nodes.y;
        const glm::ivec3 p(int(d.node % nx), int((d.node / nx) % m_nodes.y), int(d.node / nxy));
        lo = glm::min(lo, p);
        hi = glm::max(hi, p);
    }
    std::sort(
        out.nodes.begin(), out.nodes.end(), [](const NodeDelta &a, const NodeDelta &b) { return a.node < b.node; });
    if (!out.nodes.empty()) {
        out.dirtyMin = lo;
        out.dirtyMax = hi;
    }
    return out;
}

} // namespace palpate
