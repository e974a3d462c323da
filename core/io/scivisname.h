// SPDX-License-Identifier: MIT
#pragma once

#include "core/voxeltype.h"

#include <QString>

#include <glm/glm.hpp>

#include <optional>

namespace palpate {

// What an Open SciVis file name `name_WxHxD_type.raw` says: dims (x fastest), the sample type, little-endian,
// no header (formats.md §2a).
struct SciVisName
{
    QString name;
    glm::ivec3 dims { 0 };
    VoxelType type = VoxelType::UInt8;
    bool float64 = false; // "float64": narrowed to float32 when read (type is then Float32)
};

// Parses a file name (a path is fine; only its last component counts). nullopt when it does not follow the
// convention, when a dimension is zero or does not fit an int, or the type is unknown.
std::optional<SciVisName> parseSciVisName(const QString &fileName);

} // namespace palpate
