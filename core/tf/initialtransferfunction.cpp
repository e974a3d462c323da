// SPDX-License-Identifier: MIT
#include "core/tf/initialtransferfunction.h"

#include "core/tf/tfpresets.h"

#include <QRegularExpression>

#include <optional>

namespace palpate {

namespace {

// Metadata keys differ in case between readers (DICOM keywords vs. lowercase for the others).
QString metadataValue(const Volume &v, const QString &key)
{
    for (auto it = v.metadata.cbegin(); it != v.metadata.cend(); ++it)
        if (it.key().compare(key, Qt::CaseInsensitive) == 0)
            return it.value();
    return {};
}

// The first number of a DICOM multi-valued string such as "40\400".
std::optional<double> firstNumber(const QString &text)
{
    const QString first = text.split(QRegularExpression(QStringLiteral("[\\\\,\\s]+")), Qt::SkipEmptyParts).value(0);
    bool ok = false;
    const double v = first.toDouble(&ok);
    return ok ? std::optional<double>(v) : std::nullopt;
}

} // namespace

TransferFunction windowRamp(double lo, double hi)
{
    if (!(hi > lo))
        hi = lo + 1.0;
    TransferFunction tf;
    tf.setPoints({
        {lo, glm::vec3(0.0f), 0.0},
        {lo + 0.25 * (hi - lo), glm::vec3(0.55f, 0.25f, 0.15f), 0.02},
        {lo + 0.6 * (hi - lo), glm::vec3(0.9f, 0.6f, 0.35f), 0.25},
        {hi, glm::vec3(1.0f, 0.97f, 0.9f), 0.8},
    });
    return tf;
}

TransferFunction initialTransferFunction(const Volume &volume)
{
    const Histogram &h = volume.histogram();
    if (const QString id = metadataValue(volume, QStringLiteral("DefaultTransferFunction")); !id.isEmpty()) {
        if (auto tf = TfPresets::load(id, h))
            return *tf;
    }
    const auto centre = firstNumber(metadataValue(volume, QStringLiteral("WindowCenter")));
    const auto width = firstNumber(metadataValue(volume, QStringLiteral("WindowWidth")));
    if (centre && width && *width > 0.0)
        return windowRamp(*centre - 0.5 * *width, *centre + 0.5 * *width);
    if (metadataValue(volume, QStringLiteral("Modality")).compare(QStringLiteral("CT"), Qt::CaseInsensitive) == 0
        && volume.minValue() < -500.0) {
        if (auto tf = TfPresets::load(QStringLiteral("ct-soft-tissue"), h))
            return *tf;
    }
    return TransferFunction::defaultRamp(h);
}

} // namespace palpate
