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
        { lo, glm::vec3(0.0f), 0.0 },
        { lo + 0.25 * (hi - lo), glm::vec3(0.55f, 0.25f, 0.15f), 0.02 },
        { lo + 0.6 * (hi - lo), glm::vec3(0.9f, 0.6f, 0.35f), 0.25 },
        { hi, glm::vec3(1.0f, 0.97f, 0.9f), 0.8 },
    });
    return tf;
}

double visibleFraction(const TransferFunction &tf, const Histogram &histogram)
{
    const std::uint64_t total = histogram.total();
    if (total == 0)
        return 0.0;
    std::uint64_t visible = 0;
    for (int b = 0; b < int(histogram.counts.size()); ++b)
        if (tf.sample(histogram.binCentre(b)).a >= 1.0f / 255.0f)
            visible += histogram.counts[std::size_t(b)];
    return double(visible) / double(total);
}

InitialTransferFunction chooseInitialTransferFunction(const Volume &volume)
{
    const Histogram &h = volume.histogram();
    // The first choice that applies, and what to call it if it shows nothing.
    std::optional<TransferFunction> first;
    QString what;
    if (const QString id = metadataValue(volume, QStringLiteral("DefaultTransferFunction")); !id.isEmpty()) {
        first = TfPresets::load(id, h);
        what = QStringLiteral("The preset '%1'").arg(id);
    }
    if (!first) {
        const auto centre = firstNumber(metadataValue(volume, QStringLiteral("WindowCenter")));
        const auto width = firstNumber(metadataValue(volume, QStringLiteral("WindowWidth")));
        if (centre && width && *width > 0.0) {
            first = windowRamp(*centre - 0.5 * *width, *centre + 0.5 * *width);
            what = QStringLiteral("The file's display window (%1 ± %2)").arg(*centre).arg(0.5 * *width);
        }
    }
    if (!first
        && metadataValue(volume, QStringLiteral("Modality")).compare(QStringLiteral("CT"), Qt::CaseInsensitive) == 0
        && volume.minValue() < -500.0) {
        first = TfPresets::load(QStringLiteral("ct-soft-tissue"), h);
        what = QStringLiteral("The CT soft-tissue preset");
    }
    InitialTransferFunction out;
    out.tf = TransferFunction::defaultRamp(h);
    if (!first)
        return out;
    if (visibleFraction(*first, h) >= kMinVisibleFraction) {
        out.tf = *first;
        return out;
    }
    out.fallbackNote = QStringLiteral("%1 shows almost none of this volume (values %2 to %3): opened with a ramp over "
                                      "its data instead.")
                           .arg(what)
                           .arg(volume.minValue())
                           .arg(volume.maxValue());
    return out;
}

TransferFunction initialTransferFunction(const Volume &volume)
{
    return chooseInitialTransferFunction(volume).tf;
}

} // namespace palpate
