// SPDX-License-Identifier: MIT
#pragma once

#include "core/histogram.h"
#include "core/volumegeometry.h"
#include "core/voxeltype.h"

#include <QMap>
#include <QString>

#include <cstddef>
#include <cstdint>
#include <memory>
#include <mutex>

namespace palpate {

// A scalar volume in data units (HU for CT): geometry, voxel type, contiguous voxels (x fastest, 64-bit
// indexing), metadata and a revision counter that GPU copies compare against to know when to re-upload.
class Volume
{
public:
    // Allocates an uninitialised voxel buffer. Returns null with *error set when the geometry is invalid,
    // the byte count overflows, or the allocation fails — callers never see a half-made volume.
    static std::shared_ptr<Volume> create(const VolumeGeometry &geometry, VoxelType type, QString *error = nullptr);

    // Bytes a volume of this size and type needs, or -1 when the product overflows 63 bits.
    static std::int64_t requiredBytes(const glm::ivec3 &dims, VoxelType type);

    const VolumeGeometry &geometry() const { return m_geometry; }
    void setGeometry(const VolumeGeometry &g); // keeps dims; changes spacing/origin/direction
    glm::ivec3 dims() const { return m_geometry.dims; }
    VoxelType voxelType() const { return m_type; }
    std::int64_t voxelCount() const { return m_geometry.voxelCount(); }
    std::int64_t byteSize() const { return voxelCount() * std::int64_t(voxelTypeSize(m_type)); }

    void *data() { return m_data.get(); }
    const void *data() const { return m_data.get(); }
    template<typename T> T *dataAs() { return reinterpret_cast<T *>(m_data.get()); }
    template<typename T> const T *dataAs() const { return reinterpret_cast<const T *>(m_data.get()); }

    std::int64_t linearIndex(int i, int j, int k) const
    {
        return std::int64_t(i)
            + std::int64_t(m_geometry.dims.x) * (std::int64_t(j) + std::int64_t(m_geometry.dims.y) * k);
    }
    double value(std::int64_t linear) const;
    double value(int i, int j, int k) const { return value(linearIndex(i, j, k)); }
    void setValue(int i, int j, int k, double v); // rounds and clamps to the voxel type
    // Trilinear interpolation at a continuous voxel index; clamps to the border.
    double sampleLinear(const glm::dvec3 &index) const;

    // Statistics over the whole volume, computed once on first use (thread-safe) and reset by markModified().
    double minValue() const;
    double maxValue() const;
    const Histogram &histogram() const; // 256 bins over [min, max]

    QMap<QString, QString> metadata;

    std::uint64_t revision() const { return m_revision; }
    // Call after writing voxels: bumps the revision and drops cached statistics.
    void markModified();

private:
    Volume() = default;
    void computeStatistics() const;

    VolumeGeometry m_geometry;
    VoxelType m_type = VoxelType::UInt8;
    std::unique_ptr<std::byte[]> m_data;
    std::uint64_t m_revision = 1;

    mutable std::mutex m_statsMutex;
    mutable bool m_statsValid = false;
    mutable double m_min = 0.0;
    mutable double m_max = 0.0;
    mutable Histogram m_histogram;
};

using VolumePtr = std::shared_ptr<Volume>;
using ConstVolumePtr = std::shared_ptr<const Volume>;

} // namespace palpate
