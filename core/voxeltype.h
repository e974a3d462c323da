// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <cstddef>
#include <cstdint>
#include <optional>

namespace palpate {

enum class VoxelType { UInt8, Int8, UInt16, Int16, UInt32, Int32, Float32 };

std::size_t voxelTypeSize(VoxelType type);
QString voxelTypeName(VoxelType type); // "uint8", "int16", "float32", ...
std::optional<VoxelType> voxelTypeFromName(const QString &name); // accepts our names and common aliases
bool voxelTypeIsSigned(VoxelType type);
bool voxelTypeIsInteger(VoxelType type);

// Calls f(T{}) with the C++ type that matches `type`.
template<typename F> decltype(auto) dispatchVoxelType(VoxelType type, F &&f)
{
    switch (type) {
    case VoxelType::UInt8:
        return f(std::uint8_t {});
    case VoxelType::Int8:
        return f(std::int8_t {});
    case VoxelType::UInt16:
        return f(std::uint16_t {});
    case VoxelType::Int16:
        return f(std::int16_t {});
    case VoxelType::UInt32:
        return f(std::uint32_t {});
    case VoxelType::Int32:
        return f(std::int32_t {});
    case VoxelType::Float32:
        break;
    }
    return f(float {});
}

} // namespace palpate
