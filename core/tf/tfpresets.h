// SPDX-License-Identifier: MIT
#pragma once

#include "core/histogram.h"
#include "core/tf/transferfunction.h"

#include <QString>

#include <optional>
#include <vector>

namespace palpate {

// One entry of the preset list: the id is the resource's base name (":/presets/<id>.json").
struct TfPresetInfo
{
    QString id;
    QString name; // for menus, e.g. "CT bone"
    QString modality; // "CT", "MR", or empty for the automatic ramp
    QString description; // one sentence for tool tips
};

// The transfer-function presets embedded as JSON resources, plus the automatic ramp over the volume's
// histogram (TransferFunction::defaultRamp), which is listed first under kAutomaticId.
class TfPresets
{
public:
    static constexpr auto kAutomaticId = "automatic";

    static std::vector<TfPresetInfo> list();
    // The histogram is only read for kAutomaticId. An unknown id or a broken resource returns nothing and
    // says why in *error.
    static std::optional<TransferFunction> load(
        const QString &id, const Histogram &histogram, QString *error = nullptr);
};

} // namespace palpate
