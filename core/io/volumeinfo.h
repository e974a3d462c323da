// SPDX-License-Identifier: MIT
#pragma once

#include "core/volume.h"

#include <QJsonObject>
#include <QString>

namespace palpate {

// What `palpate --info` prints: dims, voxel type, spacing, origin, direction, value range, metadata.
QJsonObject volumeInfoJson(const Volume &volume, const QString &source);
QString volumeInfoText(const Volume &volume, const QString &source);
// "256×256×225 uint8, 1×1×1 mm" for status bars and titles.
QString volumeSummary(const Volume &volume);

} // namespace palpate
