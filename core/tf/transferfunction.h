// SPDX-License-Identifier: MIT
#pragma once

#include "core/histogram.h"

#include <glm/glm.hpp>

#include <QByteArray>
#include <QString>

#include <cstdint>
#include <optional>
#include <vector>

namespace palpate {

// One control point of a transfer function, in data units (HU for CT).
struct TfPoint
{
    double value = 0.0;
    glm::vec3 color { 1.0f };
    double opacity = 0.0; // per unit distance (the renderer corrects it for its sample distance)

    bool operator==(const TfPoint &) const = default;
};

// One point of the stiffness curve: how rigid tissue of this value is, 0 (softest) .. 1 (rigid).
struct StiffnessPoint
{
    double value = 0.0;
    double stiffness = 0.0;

    bool operator==(const StiffnessPoint &) const = default;
};

// Piecewise-linear colour/opacity over data values, clamped outside the first and last point, plus the
// stiffness curve the deformation engine reads. Every change bumps revision(), which GPU copies compare to
// decide whether to re-upload (as VTK does with the TF's modification time).
class TransferFunction
{
public:
    TransferFunction() = default;

    const std::vector<TfPoint> &points() const { return m_points; }
    void setPoints(std::vector<TfPoint> points); // sorts by value
    int addPoint(const TfPoint &p); // returns the index it landed at
    void setPoint(int index, const TfPoint &p); // may re-sort; keeps the point's identity by value order
    void removePoint(int index);

    const std::vector<StiffnessPoint> &stiffnessCurve() const { return m_stiffness; }
    void setStiffnessCurve(std::vector<StiffnessPoint> curve); // sorts by value

    glm::vec4 sample(double value) const; // rgb, opacity; transparent black when empty
    double sampleStiffness(double value) const; // 0 when the curve is empty (uniform soft tissue)

    // n samples over [lo, hi], sample i at lo + i*(hi-lo)/(n-1).
    std::vector<glm::vec4> bake(double lo, double hi, int n) const;

    std::uint64_t revision() const { return m_revision; }

    // A ramp over the 2nd-98th percentile of the histogram: a default that shows something on any volume.
    static TransferFunction defaultRamp(const Histogram &histogram);

    // JSON form (see transferfunctionjson.cpp): {"format": "palpate-transfer-function", "version": 1,
    // "points": [{"value", "color": [r, g, b], "opacity"}], "stiffness": [{"value", "stiffness"}]}.
    // Extra keys (a preset's "name", "id", "modality") are ignored. Values round-trip exactly.
    static constexpr int kJsonVersion = 1;
    static std::optional<TransferFunction> fromJson(const QByteArray &json, QString *error = nullptr);
    QByteArray toJson() const;
    // File forms of the above; the error names the path. A failed load returns nothing, so the caller's
    // current TF stays as it was; save goes through QSaveFile.
    static std::optional<TransferFunction> loadFromFile(const QString &path, QString *error = nullptr);
    bool saveToFile(const QString &path, QString *error = nullptr) const;

    bool operator==(const TransferFunction &o) const { return m_points == o.m_points && m_stiffness == o.m_stiffness; }

private:
    void touch();

    std::vector<TfPoint> m_points;
    std::vector<StiffnessPoint> m_stiffness;
    std::uint64_t m_revision = 1;
};

} // namespace palpate
