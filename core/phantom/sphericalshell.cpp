// SPDX-License-Identifier: MIT
#include "core/phantom/sphericalshell.h"

#include "core/phantom/phantomgrid.h"

namespace palpate {

namespace {
constexpr double kBoxMm = 128.0;
constexpr double kInner = 0.6;
constexpr double kOuter = 0.8;
} // namespace

std::uint8_t sphericalShellValue(const glm::dvec3 &p)
{
    const double r2 = glm::dot(p, p);
    if (r2 < kInner * kInner)
        return 40;
    if (r2 <= kOuter * kOuter)
        return 200;
    return 0;
}

VolumePtr sphericalShell(int n, QString *error)
{
    VolumePtr volume = createPhantomVolume(n, kBoxMm, VoxelType::UInt8, error);
    if (!volume)
        return nullptr;
    auto *out = volume->dataAs<std::uint8_t>();
    parallelForSlices(n, [&](int k) {
        for (int j = 0; j < n; ++j) {
            std::uint8_t *row = out + volume->linearIndex(0, j, k);
            for (int i = 0; i < n; ++i)
                row[i] = sphericalShellValue(
                    glm::dvec3(phantomCoordinate(i, n), phantomCoordinate(j, n), phantomCoordinate(k, n)));
        }
    });
    volume->metadata.insert(QStringLiteral("description"),
        QStringLiteral("spherical shell (radii 0.6–0.8 of the half box), %1×%1×%1").arg(n));
    volume->metadata.insert(QStringLiteral("modality"), QStringLiteral("synthetic"));
    volume->metadata.insert(QStringLiteral("format"), QStringLiteral("built-in phantom"));
    return volume;
}

} // namespace palpate
