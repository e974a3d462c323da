// SPDX-License-Identifier: MIT
#include "core/io/dicomstack.h"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace palpate {

namespace {

// Slicer's DICOMUtils uses 0.01 mm between gaps; DS values carry about six significant digits, so allow
// a relative part too for large coordinates.
double gapTolerance(double gap)
{
    return std::max(0.01, 1e-3 * std::abs(gap));
}

} // namespace

DicomStack sortDicomStack(const std::vector<glm::dvec3> &positions, const std::array<double, 6> &iop,
    const std::vector<int> &instanceNumbers, double fallbackSpacing)
{
    DicomStack s;
    const int n = int(positions.size());
    glm::dvec3 row = glm::normalize(glm::dvec3(iop[0], iop[1], iop[2]));
    glm::dvec3 col = glm::dvec3(iop[3], iop[4], iop[5]);
    col = glm::normalize(col - glm::dot(col, row) * row); // IOP as written is only orthogonal to ~1e-4
    const glm::dvec3 normal = glm::cross(row, col);
    s.direction = glm::dmat3(row, col, normal);
    if (!(fallbackSpacing > 0.0) || !std::isfinite(fallbackSpacing))
        fallbackSpacing = 1.0;
    s.sliceSpacing = fallbackSpacing;
    if (n == 0)
        return s;

    std::vector<double> key(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i)
        key[std::size_t(i)] = glm::dot(normal, positions[std::size_t(i)]);
    std::vector<int> idx(static_cast<std::size_t>(n));
    std::iota(idx.begin(), idx.end(), 0);
    auto inst = [&](int i) { return std::size_t(i) < instanceNumbers.size() ? instanceNumbers[std::size_t(i)] : i; };
    std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) {
        if (key[std::size_t(a)] != key[std::size_t(b)])
            return key[std::size_t(a)] < key[std::size_t(b)];
        return inst(a) < inst(b);
    });

    const double range = key[std::size_t(idx.back())] - key[std::size_t(idx.front())];
    if (n > 1 && range < 0.01) {
        // GDCM refuses this ordering too ("all images have the exact same image position"): projections or
        // a time series, not a volume. Keep the acquisition order so the user can still page through them.
        std::stable_sort(idx.begin(), idx.end(), [&](int a, int b) { return inst(a) < inst(b); });
        s.order = idx;
        s.origin = positions[std::size_t(idx.front())];
        s.warnings << QStringLiteral("all %1 images share one position along the slice normal (projections or a time "
                                     "series?): stacked by InstanceNumber %2 mm apart, the geometry is not physical")
                          .arg(n)
                          .arg(fallbackSpacing);
        return s;
    }

    // Repeated positions (multi-echo, 4D, duplicates): keep the first image at each position.
    std::vector<int> kept;
    int dropped = 0;
    for (int i : idx) {
        if (!kept.empty() && std::abs(key[std::size_t(i)] - key[std::size_t(kept.back())]) < 0.01) {
            ++dropped;
            continue;
        }
        kept.push_back(i);
    }
    if (dropped > 0)
        s.warnings << QStringLiteral(
            "%1 image(s) repeat a slice position (multi-echo, 4D or duplicate files?): kept the "
            "first image at each of the %2 positions")
                          .arg(dropped)
                          .arg(kept.size());
    s.order = kept;
    s.origin = positions[std::size_t(kept.front())];
    const int m = int(kept.size());
    if (m < 2)
        return s;

    std::vector<double> gaps;
    for (int i = 1; i < m; ++i)
        gaps.push_back(key[std::size_t(kept[std::size_t(i)])] - key[std::size_t(kept[std::size_t(i - 1)])]);
    std::vector<double> sorted = gaps;
    std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    const auto [minIt, maxIt] = std::minmax_element(gaps.begin(), gaps.end());
    // The mean keeps the first and last slice where they are even when the stack is irregular.
    s.sliceSpacing = (key[std::size_t(kept.back())] - key[std::size_t(kept.front())]) / double(m - 1);

    int missing = 0;
    for (double g : gaps) {
        if (g > 1.5 * median)
            missing += int(std::lround(g / median)) - 1;
    }
    if (missing > 0)
        s.warnings << QStringLiteral(
            "about %1 missing slice(s): gaps between slices range from %2 to %3 mm (typical %4 mm)")
                          .arg(missing)
                          .arg(*minIt, 0, 'g', 6)
                          .arg(*maxIt, 0, 'g', 6)
                          .arg(median, 0, 'g', 6);
    else if (*maxIt - *minIt > gapTolerance(median))
        s.warnings << QStringLiteral(
            "slices are not equally spaced (gaps from %1 to %2 mm); using the mean spacing %3 mm")
                          .arg(*minIt, 0, 'g', 6)
                          .arg(*maxIt, 0, 'g', 6)
                          .arg(s.sliceSpacing, 0, 'g', 6);

    // Gantry tilt: the slice vector leaves the normal; a direction matrix cannot hold the shear.
    const glm::dvec3 along = positions[std::size_t(kept.back())] - positions[std::size_t(kept.front())];
    const double len = glm::length(along);
    if (len > 0.0) {
        const double angle = std::acos(std::clamp(glm::dot(along / len, normal), -1.0, 1.0)) * 180.0 / M_PI;
        if (angle > 0.5)
            s.warnings << QStringLiteral(
                "the stack is sheared by %1° (gantry tilt?): shown unsheared along the slice normal")
                              .arg(angle, 0, 'f', 1);
    }
    return s;
}

} // namespace palpate
