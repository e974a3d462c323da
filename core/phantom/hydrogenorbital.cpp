// SPDX-License-Identifier: MIT
#include "core/phantom/hydrogenorbital.h"

#include "core/phantom/phantomgrid.h"

#include <cmath>

namespace palpate {

namespace {
constexpr double kBoxMm = 128.0;
constexpr double kHalfBoxBohr = 20.0;
// max of e^(−2r/3)(3z² − r²)² is on the z axis, where it is 4 r⁴ e^(−2r/3), largest at r = 6.
const double kPeak = 4.0 * std::pow(6.0, 4) * std::exp(-4.0);
} // namespace

double hydrogenOrbitalDensity(const glm::dvec3 &p)
{
    const double r2 = glm::dot(p, p);
    const double angular = 3.0 * p.z * p.z - r2;
    return std::exp(-2.0 / 3.0 * std::sqrt(r2)) * angular * angular / kPeak;
}

VolumePtr hydrogenOrbital(int n, QString *error)
{
    VolumePtr volume = createPhantomVolume(n, kBoxMm, VoxelType::Float32, error);
    if (!volume)
        return nullptr;
    auto *out = volume->dataAs<float>();
    parallelForSlices(n, [&](int k) {
        const double z = phantomCoordinate(k, n) * kHalfBoxBohr;
        for (int j = 0; j < n; ++j) {
            const double y = phantomCoordinate(j, n) * kHalfBoxBohr;
            float *row = out + volume->linearIndex(0, j, k);
            for (int i = 0; i < n; ++i)
                row[i] = float(hydrogenOrbitalDensity(glm::dvec3(phantomCoordinate(i, n) * kHalfBoxBohr, y, z)));
        }
    });
    volume->metadata.insert(
        QStringLiteral("description"), QStringLiteral("hydrogen 3d_z² orbital |ψ|², ±20 Bohr radii, %1×%1×%1").arg(n));
    volume->metadata.insert(QStringLiteral("modality"), QStringLiteral("synthetic"));
    volume->metadata.insert(QStringLiteral("units"), QStringLiteral("|ψ|² / peak"));
    volume->metadata.insert(QStringLiteral("format"), QStringLiteral("built-in phantom"));
    return volume;
}

} // namespace palpate
