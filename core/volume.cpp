// SPDX-License-Identifier: MIT
#include "core/volume.h"

#include "core/trilinear.h"

#include "core/io/allocationlimit.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>

namespace palpate {

namespace {

template<typename T> T clampRound(double v)
{
    if constexpr (std::is_floating_point_v<T>) {
        return T(v);
    } else {
        const double lo = double(std::numeric_limits<T>::lowest());
        const double hi = double(std::numeric_limits<T>::max());
        if (std::isnan(v))
            return T(0);
        return T(std::clamp(std::round(v), lo, hi));
    }
}

} // namespace

std::int64_t Volume::requiredBytes(const glm::ivec3 &dims, VoxelType type)
{
    if (dims.x <= 0 || dims.y <= 0 || dims.z <= 0)
        return -1;
    const auto limit = std::numeric_limits<std::int64_t>::max();
    std::int64_t n = dims.x;
    for (std::int64_t d : { std::int64_t(dims.y), std::int64_t(dims.z), std::int64_t(voxelTypeSize(type)) }) {
        if (n > limit / d)
            return -1;
        n *= d;
    }
    return n;
}

std::shared_ptr<Volume> Volume::create(const VolumeGeometry &geometry, VoxelType type, QString *error)
{
    auto fail = [error](const QString &why) {
        if (error)
            *error = why;
        return std::shared_ptr<Volume>();
    };
    if (!geometry.isValid())
        return fail(QStringLiteral("invalid volume geometry (dims %1×%2×%3)")
                        .arg(geometry.dims.x)
                        .arg(geometry.dims.y)
                        .arg(geometry.dims.z));
    const std::int64_t bytes = requiredBytes(geometry.dims, type);
    if (bytes < 0 || std::uint64_t(bytes) > std::uint64_t(std::numeric_limits<std::size_t>::max()))
        return fail(QStringLiteral("volume size %1×%2×%3 overflows")
                        .arg(geometry.dims.x)
                        .arg(geometry.dims.y)
                        .arg(geometry.dims.z));
    if (const QString why = checkVolumeAllocation(bytes,
            QStringLiteral("a %1×%2×%3 %4 volume")
                .arg(geometry.dims.x)
                .arg(geometry.dims.y)
                .arg(geometry.dims.z)
                .arg(voxelTypeName(type)));
        !why.isEmpty())
        return fail(why);
    std::shared_ptr<Volume> v(new Volume);
    v->m_geometry = geometry;
    v->m_type = type;
    try {
        v->m_data = std::make_unique_for_overwrite<std::byte[]>(std::size_t(bytes));
    } catch (const std::bad_alloc &) {
        return fail(
            QStringLiteral("not enough memory for a %1 MiB volume").arg(double(bytes) / (1024.0 * 1024.0), 0, 'f', 1));
    }
    return v;
}

void Volume::setGeometry(const VolumeGeometry &g)
{
    Q_ASSERT(g.dims == m_geometry.dims);
    m_geometry.spacing = g.spacing;
    m_geometry.origin = g.origin;
    m_geometry.direction = g.direction;
    ++m_revision;
}

double Volume::value(std::int64_t linear) const
{
    return dispatchVoxelType(m_type, [&](auto tag) {
        using T = decltype(tag);
        return double(reinterpret_cast<const T *>(m_data.get())[linear]);
    });
}

void Volume::setValue(int i, int j, int k, double v)
{
    const std::int64_t n = linearIndex(i, j, k);
    dispatchVoxelType(m_type, [&](auto tag) {
        using T = decltype(tag);
        reinterpret_cast<T *>(m_data.get())[n] = clampRound<T>(v);
    });
}

double Volume::sampleLinear(const glm::dvec3 &index) const
{
    return dispatchVoxelType(m_type, [&](auto tag) {
        using T = decltype(tag);
        return trilinearClamped(reinterpret_cast<const T *>(m_data.get()), m_geometry.dims, index);
    });
}

void Volume::computeStatistics() const
{
    // Caller holds m_statsMutex.
    const std::int64_t n = voxelCount();
    dispatchVoxelType(m_type, [&](auto tag) {
        using T = decltype(tag);
        const T *d = reinterpret_cast<const T *>(m_data.get());
        double lo = std::numeric_limits<double>::infinity();
        double hi = -lo;
        for (std::int64_t i = 0; i < n; ++i) {
            const double v = double(d[i]);
            if (std::isfinite(v)) {
                lo = std::min(lo, v);
                hi = std::max(hi, v);
            }
        }
        if (!(lo <= hi))
            lo = hi = 0.0;
        m_min = lo;
        m_max = hi;
        constexpr int bins = 256;
        m_histogram.lo = lo;
        m_histogram.hi = hi > lo ? hi : lo + std::max(1.0, std::abs(lo) * 1e-6); // lo + 1 == lo when |lo| > 2^53
        m_histogram.counts.assign(bins, 0);
        const double scale = bins / (m_histogram.hi - m_histogram.lo);
        for (std::int64_t i = 0; i < n; ++i) {
            const double v = double(d[i]);
            if (!std::isfinite(v))
                continue;
            const double t = (v - lo) * scale;
            const int b = t >= bins - 1 ? bins - 1 : (t > 0.0 ? int(t) : 0); // range first: int(NaN or 1e300) is UB
            ++m_histogram.counts[std::size_t(b)];
        }
    });
    m_statsValid = true;
}

double Volume::minValue() const
{
    std::lock_guard lock(m_statsMutex);
    if (!m_statsValid)
        computeStatistics();
    return m_min;
}

double Volume::maxValue() const
{
    std::lock_guard lock(m_statsMutex);
    if (!m_statsValid)
        computeStatistics();
    return m_max;
}

const Histogram &Volume::histogram() const
{
    std::lock_guard lock(m_statsMutex);
    if (!m_statsValid)
        computeStatistics();
    return m_histogram;
}

void Volume::markModified()
{
    std::lock_guard lock(m_statsMutex);
    m_statsValid = false;
    ++m_revision;
}

} // namespace palpate
