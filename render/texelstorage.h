// SPDX-License-Identifier: MIT
#pragma once

#include "core/voxeltype.h"

#include <cstddef>
#include <cstdint>
#include <type_traits>

namespace palpate {

// The texel values VolumeTexture and NeighbourTextures store: signed integers shifted to unsigned (so normalised
// R8/R16 stay exact and linear), 32-bit types as float.
template<typename T> auto storageValue(T v)
{
    if constexpr (std::is_same_v<T, std::uint8_t> || std::is_same_v<T, std::uint16_t>)
        return v;
    else if constexpr (std::is_same_v<T, std::int8_t>)
        return std::uint8_t(int(v) + 128);
    else if constexpr (std::is_same_v<T, std::int16_t>)
        return std::uint16_t(int(v) + 32768);
    else
        return float(v);
}

inline std::size_t storageSize(VoxelType t)
{
    switch (t) {
    case VoxelType::UInt8:
    case VoxelType::Int8:
        return 1;
    case VoxelType::UInt16:
    case VoxelType::Int16:
        return 2;
    default:
        return 4;
    }
}

} // namespace palpate
