// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/nodedelta.h"

#include <cstdint>
#include <vector>

namespace palpate {

// Folds the deltas of one stroke (each mouse move's grab or push, and the reverts a grab makes to re-apply its
// total drag) into one sparse delta: per node the first `before` and the last `after`, so undo restores the
// field before the stroke bit for bit and redo the field after it. Nodes that end where they began are left
// out. It also keeps the strokes the engine logged, in order, so undo and redo keep the stroke log in step.
class DeformDeltaComposer
{
public:
    // Starts a stroke on a field of `nodes` (reuses the index buffer when the node count is the same).
    void begin(const glm::ivec3 &nodes);
    void add(const DeformationDelta &delta); // a change the engine made
    void addReverted(const DeformationDelta &delta); // a change the engine undid (revertDeformationDelta)

    // The composed change since begin(): nodes in index order, their dirty box, no stroke.
    DeformationDelta result() const;
    const std::vector<Stroke> &strokes() const { return m_strokes; }
    bool changed() const;
    // Every node the stroke touched so far (settle() relaxes these), in the order first touched.
    std::vector<std::int64_t> touchedNodes() const;

private:
    void record(std::int64_t node, const glm::vec3 &before, const glm::vec3 &after);

    glm::ivec3 m_nodes { 0 };
    std::vector<std::int32_t> m_slot; // node -> index into m_changes + 1; 0: untouched
    std::vector<NodeDelta> m_changes;
    std::vector<Stroke> m_strokes;
};

} // namespace palpate
