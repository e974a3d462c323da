// SPDX-License-Identifier: MIT
#include "core/voxeltype.h"

namespace palpate {

std::size_t voxelTypeSize(VoxelType type)
{
    return dispatchVoxelType(type, [](auto v) { return sizeof(v); });
}

QString voxelTypeName(VoxelType type)
{
    switch (type) {
    case VoxelType::UInt8:
        return QStringLiteral("uint8");
    case VoxelType::Int8:
        return QStringLiteral("int8");
    case VoxelType::UInt16:
        return QStringLiteral("uint16");
    case VoxelType::Int16:
        return QStringLiteral("int16");
    case VoxelType::UInt32:
        return QStringLiteral("uint32");
    case VoxelType::Int32:
        return QStringLiteral("int32");
    case VoxelType::Float32:
        return QStringLiteral("float32");
    }
    return QStringLiteral("float32");
}

std::optional<VoxelType> voxelTypeFromName(const QString &name)
{
    const QString n = name.trimmed().toLower();
    if (n == u"uint8" || n == u"uchar" || n == u"u8" || n == u"unsigned char" || n == u"uint8_t" || n == u"byte")
        return VoxelType::UInt8;
    if (n == u"int8" || n == u"char" || n == u"signed char" || n == u"s8" || n == u"int8_t")
        return VoxelType::Int8;
    if (n == u"uint16" || n == u"ushort" || n == u"u16" || n == u"unsigned short" || n == u"uint16_t")
        return VoxelType::UInt16;
    if (n == u"int16" || n == u"short" || n == u"s16" || n == u"signed short" || n == u"int16_t" || n == u"short int")
        return VoxelType::Int16;
    if (n == u"uint32" || n == u"uint" || n == u"u32" || n == u"unsigned int" || n == u"uint32_t")
        return VoxelType::UInt32;
    if (n == u"int32" || n == u"int" || n == u"s32" || n == u"signed int" || n == u"int32_t")
        return VoxelType::Int32;
    if (n == u"float32" || n == u"float" || n == u"f32")
        return VoxelType::Float32;
    return std::nullopt;
}

bool voxelTypeIsSigned(VoxelType type)
{
    return type == VoxelType::Int8 || type == VoxelType::Int16 || type == VoxelType::Int32
        || type == VoxelType::Float32;
}

bool voxelTypeIsInteger(VoxelType type)
{
    return type != VoxelType::Float32;
}

} // namespace palpate
