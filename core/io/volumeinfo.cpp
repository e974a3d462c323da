// SPDX-License-Identifier: MIT
#include "core/io/volumeinfo.h"

#include <QJsonArray>

namespace palpate {

namespace {

QJsonArray toArray(const glm::dvec3 &v)
{
    return QJsonArray { v.x, v.y, v.z };
}

QString vecText(const glm::dvec3 &v)
{
    return QStringLiteral("%1 %2 %3").arg(v.x, 0, 'g', 8).arg(v.y, 0, 'g', 8).arg(v.z, 0, 'g', 8);
}

} // namespace

QJsonObject volumeInfoJson(const Volume &volume, const QString &source)
{
    const VolumeGeometry &g = volume.geometry();
    QJsonObject meta;
    for (auto it = volume.metadata.cbegin(); it != volume.metadata.cend(); ++it)
        meta.insert(it.key(), it.value());
    QJsonArray direction;
    for (int col = 0; col < 3; ++col)
        direction.append(toArray(g.direction[col]));
    return QJsonObject {
        { QStringLiteral("source"), source },
        { QStringLiteral("dims"), QJsonArray { g.dims.x, g.dims.y, g.dims.z } },
        { QStringLiteral("voxel_type"), voxelTypeName(volume.voxelType()) },
        { QStringLiteral("spacing_mm"), toArray(g.spacing) },
        { QStringLiteral("origin_lps_mm"), toArray(g.origin) },
        { QStringLiteral("direction_columns_lps"), direction },
        { QStringLiteral("value_range"), QJsonArray { volume.minValue(), volume.maxValue() } },
        { QStringLiteral("bytes"), double(volume.byteSize()) },
        { QStringLiteral("metadata"), meta },
    };
}

QString volumeInfoText(const Volume &volume, const QString &source)
{
    const VolumeGeometry &g = volume.geometry();
    QString s;
    s += QStringLiteral("source:     %1\n").arg(source);
    s += QStringLiteral("dims:       %1 %2 %3\n").arg(g.dims.x).arg(g.dims.y).arg(g.dims.z);
    s += QStringLiteral("type:       %1\n").arg(voxelTypeName(volume.voxelType()));
    s += QStringLiteral("spacing:    %1 mm\n").arg(vecText(g.spacing));
    s += QStringLiteral("origin:     %1 mm (LPS)\n").arg(vecText(g.origin));
    s += QStringLiteral("direction:  %1 | %2 | %3 (columns, LPS)\n")
             .arg(vecText(g.direction[0]), vecText(g.direction[1]), vecText(g.direction[2]));
    s += QStringLiteral("range:      %1 .. %2\n").arg(volume.minValue(), 0, 'g', 8).arg(volume.maxValue(), 0, 'g', 8);
    for (auto it = volume.metadata.cbegin(); it != volume.metadata.cend(); ++it)
        s += QStringLiteral("%1 %2\n").arg(it.key() + QLatin1Char(':'), -11).arg(it.value());
    return s;
}

QString volumeSummary(const Volume &volume)
{
    const VolumeGeometry &g = volume.geometry();
    return QStringLiteral("%1×%2×%3 %4, %5×%6×%7 mm")
        .arg(g.dims.x)
        .arg(g.dims.y)
        .arg(g.dims.z)
        .arg(voxelTypeName(volume.voxelType()))
        .arg(g.spacing.x, 0, 'g', 4)
        .arg(g.spacing.y, 0, 'g', 4)
        .arg(g.spacing.z, 0, 'g', 4);
}

} // namespace palpate
