// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace palpate::fuzz {

// The RAW harness's input: a headerless file says nothing about itself, so the first kRawPrefixBytes bytes play the
// user who fills in the import dialog (dims 1..16 per axis, voxel type, byte order, header skip 0..15) and the
// rest is the file. Header-only (used by fuzz/fuzzvolumeloader.cpp and the seed test tests/unit/tst_fuzzseeds.cpp).
constexpr std::size_t kRawPrefixBytes = 4;

inline std::optional<RawParameters> rawParametersFromPrefix(const std::uint8_t *data, std::size_t size)
{
    if (size < kRawPrefixBytes)
        return std::nullopt;
    constexpr VoxelType types[] = { VoxelType::UInt8, VoxelType::Int8, VoxelType::UInt16, VoxelType::Int16,
        VoxelType::UInt32, VoxelType::Int32, VoxelType::Float32, VoxelType::Float32 };
    RawParameters p;
    p.dims = glm::ivec3(1 + (data[0] & 15), 1 + (data[1] & 15), 1 + (data[2] & 15));
    p.type = types[data[3] & 7];
    p.bigEndian = (data[3] & 8) != 0;
    p.headerSkip = data[3] >> 4;
    return p;
}

// The prefix that rawParametersFromPrefix turns back into these parameters (for writing seeds).
inline std::optional<std::array<std::uint8_t, kRawPrefixBytes>> rawPrefixFor(
    const glm::ivec3 &dims, int typeIndex, bool bigEndian, int skip)
{
    if (glm::any(glm::lessThan(dims, glm::ivec3(1))) || glm::any(glm::greaterThan(dims, glm::ivec3(16)))
        || typeIndex < 0 || typeIndex > 6 || skip < 0 || skip > 15)
        return std::nullopt;
    return std::array<std::uint8_t, kRawPrefixBytes> { std::uint8_t(dims.x - 1), std::uint8_t(dims.y - 1),
        std::uint8_t(dims.z - 1), std::uint8_t(typeIndex | (bigEndian ? 8 : 0) | (skip << 4)) };
}

} // namespace palpate::fuzz
