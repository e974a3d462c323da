// SPDX-License-Identifier: MIT
#include "render/volumedownsampler.h"

#include <QtConcurrent/QtConcurrentMap>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace palpate {

DownsampleResult downsampleToFit(
    const ConstVolumePtr &volume, int maxDim, std::int64_t budgetBytes, std::size_t bytesPerTexel)
{
    DownsampleResult out { volume, {} };
    if (!volume)
        return out;
    const glm::ivec3 n = volume->dims();
    const double bytes = double(volume->voxelCount()) * double(bytesPerTexel);
    double r = 1.0;
    for (int a = 0; a < 3; ++a)
        r = std::min(r, double(std::max(1, maxDim)) / double(n[a]));
    if (budgetBytes > 0 && bytes > double(budgetBytes))
        r = std::min(r, std::cbrt(double(budgetBytes) / bytes));
    if (r >= 1.0)
        return out;
    const glm::ivec3 m = glm::clamp(
        glm::ivec3(glm::floor(glm::dvec3(n) * r)), glm::ivec3(1), glm::min(n, glm::ivec3(std::max(1, maxDim))));

    VolumeGeometry g = volume->geometry();
    const glm::dvec3 spacing = glm::dvec3(n) * g.spacing / glm::dvec3(m);
    g.origin = g.origin + g.direction * (0.5 * spacing - 0.5 * g.spacing); // keeps the box corner in place
    g.spacing = spacing;
    g.dims = m;
    QString error;
    VolumePtr dst = Volume::create(g, volume->voxelType(), &error);
    if (!dst)
        return out; // keep the original; the GL upload will report what failed

    // Source index range [lo, hi) of destination voxel j along one axis.
    auto range = [&](int axis, int j) {
        const int lo = int(std::floor(double(j) * n[axis] / m[axis]));
        const int hi = std::max(lo + 1, int(std::ceil(double(j + 1) * n[axis] / m[axis])));
        return std::pair<int, int>(lo, std::min(hi, n[axis]));
    };
    std::vector<int> slices(std::size_t(m.z));
    std::iota(slices.begin(), slices.end(), 0);
    dispatchVoxelType(volume->voxelType(), [&](auto tag) {
        using T = decltype(tag);
        const T *s = volume->dataAs<T>();
        T *d = dst->dataAs<T>();
        QtConcurrent::blockingMap(slices, [&](int k) {
            const auto [z0, z1] = range(2, k);
            for (int j = 0; j < m.y; ++j) {
                const auto [y0, y1] = range(1, j);
                for (int i = 0; i < m.x; ++i) {
                    const auto [x0, x1] = range(0, i);
                    double sum = 0.0;
                    for (int z = z0; z < z1; ++z)
                        for (int y = y0; y < y1; ++y) {
                            const T *row = s + volume->linearIndex(0, y, z);
                            for (int x = x0; x < x1; ++x)
                                sum += double(row[x]);
                        }
                    const double mean = sum / double((z1 - z0) * (y1 - y0) * (x1 - x0));
                    d[dst->linearIndex(i, j, k)] = std::is_floating_point_v<T> ? T(mean) : T(std::lround(mean));
                }
            }
        });
    });
    dst->metadata = volume->metadata;
    out.volume = dst;
    out.notice = QStringLiteral("Volume downsampled to fit the GPU: %1×%2×%3 → %4×%5×%6")
                     .arg(n.x)
                     .arg(n.y)
                     .arg(n.z)
                     .arg(m.x)
                     .arg(m.y)
                     .arg(m.z);
    return out;
}

} // namespace palpate
