// SPDX-License-Identifier: MIT
#include "core/phantom/shepplogan.h"

#include "core/phantom/phantomgrid.h"

#include <array>
#include <cmath>

namespace palpate {

namespace {

constexpr double kBoxMm = 256.0;
constexpr double kAirHU = -1000.0;

struct EllipsoidParameters
{
    double hu; // what this ellipsoid adds (see shepplogan.h)
    double a, b, c; // semi-axes
    double x0, y0, z0; // centre in the rotated frame, as phantom3d subtracts it
    double phi, theta, psi; // Euler angles in degrees
};

// phantom3d's modified_shepp_logan table: A replaced by the HU column, the geometry verbatim.
constexpr std::array<EllipsoidParameters, 10> kTable { {
    { +2000, .6900, .920, .810, 0, 0, 0, 0, 0, 0 },
    { -970, .6624, .874, .780, 0, -.0184, 0, 0, 0, 0 },
    { -25, .1100, .310, .220, .22, 0, 0, -18, 0, 10 },
    { -25, .1600, .410, .280, -.22, 0, 0, 18, 0, 10 },
    { +20, .2100, .250, .410, 0, .35, -.15, 0, 0, 0 },
    { +20, .0460, .046, .050, 0, .1, .25, 0, 0, 0 },
    { +20, .0460, .046, .050, 0, -.1, .25, 0, 0, 0 },
    { +20, .0460, .023, .050, -.08, -.605, 0, 0, 0, 0 },
    { +20, .0230, .023, .020, 0, -.606, 0, 0, 0, 0 },
    { +20, .0230, .046, .020, .06, -.605, 0, 0, 0, 0 },
} };

struct Ellipsoid
{
    double hu;
    glm::dmat3 rotation; // phantom3d's alpha: rotated = alpha · p
    glm::dvec3 centre; // in the rotated frame
    glm::dvec3 invAxesSq; // 1 / a², 1 / b², 1 / c²
    glm::dvec3 boundCentre; // the centre in phantom coordinates, for the bounding-sphere cull
    double boundRadius;

    bool contains(const glm::dvec3 &p) const
    {
        const glm::dvec3 q = rotation * p - centre;
        return glm::dot(q * q, invAxesSq) <= 1.0;
    }
};

std::array<Ellipsoid, 10> makeEllipsoids()
{
    std::array<Ellipsoid, 10> out {};
    for (std::size_t e = 0; e < kTable.size(); ++e) {
        const EllipsoidParameters &t = kTable[e];
        const double phi = glm::radians(t.phi), theta = glm::radians(t.theta), psi = glm::radians(t.psi);
        const double cphi = std::cos(phi), sphi = std::sin(phi), cth = std::cos(theta), sth = std::sin(theta);
        const double cpsi = std::cos(psi), spsi = std::sin(psi);
        // Rows of phantom3d's alpha; glm is column-major, so build the transpose and flip it.
        const glm::dmat3 rowsAsColumns(
            glm::dvec3(cpsi * cphi - cth * sphi * spsi, cpsi * sphi + cth * cphi * spsi, spsi * sth),
            glm::dvec3(-spsi * cphi - cth * sphi * cpsi, -spsi * sphi + cth * cphi * cpsi, cpsi * sth),
            glm::dvec3(sth * sphi, -sth * cphi, cth));
        Ellipsoid &o = out[e];
        o.hu = t.hu;
        o.rotation = glm::transpose(rowsAsColumns);
        o.centre = glm::dvec3(t.x0, t.y0, t.z0);
        o.invAxesSq = 1.0 / glm::dvec3(t.a * t.a, t.b * t.b, t.c * t.c);
        o.boundCentre = glm::transpose(o.rotation) * o.centre;
        o.boundRadius = std::max({ t.a, t.b, t.c });
    }
    return out;
}

const std::array<Ellipsoid, 10> &ellipsoids()
{
    static const std::array<Ellipsoid, 10> all = makeEllipsoids();
    return all;
}

} // namespace

double sheppLoganHU(const glm::dvec3 &p)
{
    double hu = kAirHU;
    for (const Ellipsoid &e : ellipsoids()) {
        if (e.contains(p))
            hu += e.hu;
    }
    return hu;
}

VolumePtr sheppLogan3D(int n, QString *error)
{
    VolumePtr volume = createPhantomVolume(n, kBoxMm, VoxelType::Int16, error);
    if (!volume)
        return nullptr;
    const auto &all = ellipsoids();
    auto *out = volume->dataAs<std::int16_t>();
    parallelForSlices(n, [&](int k) {
        // Phantom y is anterior, LPS y posterior: voxel row j sits at phantom y = −u(j).
        const double z = phantomCoordinate(k, n);
        std::array<const Ellipsoid *, 10> inSlice {};
        std::size_t sliceCount = 0;
        for (const Ellipsoid &e : all) {
            if (std::abs(z - e.boundCentre.z) <= e.boundRadius)
                inSlice[sliceCount++] = &e;
        }
        for (int j = 0; j < n; ++j) {
            const double y = -phantomCoordinate(j, n);
            std::array<const Ellipsoid *, 10> inRow {};
            std::size_t rowCount = 0;
            for (std::size_t s = 0; s < sliceCount; ++s) {
                if (std::abs(y - inSlice[s]->boundCentre.y) <= inSlice[s]->boundRadius)
                    inRow[rowCount++] = inSlice[s];
            }
            std::int16_t *row = out + volume->linearIndex(0, j, k);
            for (int i = 0; i < n; ++i) {
                const glm::dvec3 p(phantomCoordinate(i, n), y, z);
                double hu = kAirHU;
                for (std::size_t r = 0; r < rowCount; ++r) {
                    if (inRow[r]->contains(p))
                        hu += inRow[r]->hu;
                }
                row[i] = std::int16_t(std::lround(hu));
            }
        }
    });
    volume->metadata.insert(QStringLiteral("description"),
        QStringLiteral("3D modified Shepp–Logan head phantom (phantom3d), %1×%1×%1").arg(n));
    volume->metadata.insert(QStringLiteral("modality"), QStringLiteral("CT"));
    volume->metadata.insert(QStringLiteral("units"), QStringLiteral("HU"));
    volume->metadata.insert(QStringLiteral("DefaultTransferFunction"), QStringLiteral("phantom-shepp-logan"));
    volume->metadata.insert(QStringLiteral("format"), QStringLiteral("built-in phantom"));
    return volume;
}

} // namespace palpate
