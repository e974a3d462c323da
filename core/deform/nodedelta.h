// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/strokelog.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// One node changed by an operation: its displacement (mm, box axes) before and after, stored exactly.
struct NodeDelta
{
    std::int64_t node = 0;
    glm::vec3 before { 0.0f };
    glm::vec3 after { 0.0f };

    bool operator==(const NodeDelta &) const = default;
};

// What one operation changed: the sparse node list, the node sub-box that holds them (inclusive; the
// renderer uploads it with glTexSubImage3D) and the stroke it logged. Undo stores this, not a copy.
struct DeformationDelta
{
    std::vector<NodeDelta> nodes;
    glm::ivec3 dirtyMin { 0 };
    glm::ivec3 dirtyMax { -1 }; // empty when any component of dirtyMax < dirtyMin
    Stroke stroke;
    bool hasStroke = false;
    double appliedScale = 1.0; // < 1 when held nodes limited it: the share of its move the farthest seed made

    bool isEmpty() const { return nodes.empty(); }
};

} // namespace palpate
