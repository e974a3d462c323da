// SPDX-License-Identifier: MIT
#include "render/occupancytexture.h"

#include "core/raycast/deformedoccupancy.h"
#include "render/glallocationcheck.h"
#include "render/texture3d.h"

#include <algorithm>
#include <limits>

namespace palpate {

namespace {

// The first voxel, within the brick whose range holds the volume's extreme value, that holds it (a brick's range
// covers its one-voxel border, so the window searched is the one BrickRanges::compute took it from).
glm::ivec3 findExtremeVoxel(const Volume &v, const BrickRanges &r, bool maximum)
{
    std::int64_t best = -1;
    for (std::int64_t i = 0; i < r.brickCount(); ++i) {
        const std::size_t k = std::size_t(i);
        if (!(r.lo[k] <= r.hi[k]))
            continue;
        if (best < 0 || (maximum ? r.hi[k] > r.hi[std::size_t(best)] : r.lo[k] < r.lo[std::size_t(best)]))
            best = i;
    }
    if (best < 0)
        return glm::ivec3(0);
    const float target = maximum ? r.hi[std::size_t(best)] : r.lo[std::size_t(best)];
    const glm::ivec3 n = v.dims();
    const glm::ivec3 b(
        int(best % r.count.x), int((best / r.count.x) % r.count.y), int(best / (std::int64_t(r.count.x) * r.count.y)));
    const glm::ivec3 lo = glm::max(b * r.brickSize - 1, glm::ivec3(0));
    const glm::ivec3 hi = glm::min((b + 1) * r.brickSize, n - 1);
    glm::ivec3 found(0);
    dispatchVoxelType(v.voxelType(), [&](auto tag) {
        using T = decltype(tag);
        const T *d = v.dataAs<T>();
        for (int z = lo.z; z <= hi.z; ++z)
            for (int y = lo.y; y <= hi.y; ++y)
                for (int x = lo.x; x <= hi.x; ++x)
                    if (float(d[v.linearIndex(x, y, z)]) == target) {
                        found = glm::ivec3(x, y, z);
                        return;
                    }
    });
    return found;
}

// MIP: above every value a brick's samples can take; MinIP: below; in TF texture coordinates (u + 0.5) / size.
std::vector<float> sampleBounds(
    const TfTable &table, const std::vector<float> &lo, const std::vector<float> &hi, bool maximum, double margin)
{
    std::vector<float> out(lo.size());
    const double n = double(table.size());
    for (std::size_t i = 0; i < out.size(); ++i) {
        if (!(lo[i] <= hi[i])) { // unknown: never skipped
            out[i] = maximum ? 1e30f : -1e30f;
            continue;
        }
        const double tc = (table.coordinate(maximum ? hi[i] : lo[i]) + 0.5) / n;
        out[i] = float(maximum ? tc + margin : tc - margin);
    }
    return out;
}

constexpr double averageQuantum = 65536.0; // the average's sum is in these units (blend_projection.glsl)

bool isProjection(BlendMode mode)
{
    return mode == BlendMode::Maximum || mode == BlendMode::Minimum;
}

} // namespace

void OccupancyTexture::setVolume(const ConstVolumePtr &sampled)
{
    m_volume = sampled;
    m_useResampled = false;
    m_ranges
        = sampled ? BrickRanges::compute(*sampled, BrickRanges::defaultBrickSize(sampled->dims())) : BrickRanges {};
    m_maxVoxel = sampled ? findExtremeVoxel(*sampled, m_ranges, true) : glm::ivec3(0);
    m_minVoxel = sampled ? findExtremeVoxel(*sampled, m_ranges, false) : glm::ivec3(0);
    m_dirty = true;
}

void OccupancyTexture::setResampled(const Volume *values, const VoxelBox &box)
{
    m_dirty = true;
    m_useResampled = values != nullptr && m_volume != nullptr;
    if (!m_useResampled)
        return;
    m_resampledRanges = m_ranges;
    const glm::ivec3 n = m_volume->dims();
    const glm::ivec3 bs = m_ranges.brickSize;
    dispatchVoxelType(values->voxelType(), [&](auto tag) {
        using T = decltype(tag);
        const T *d = values->dataAs<T>();
        const glm::ivec3 first = box.lo / bs;
        const glm::ivec3 last = glm::min(box.hi / bs, m_ranges.count - 1);
        for (int bz = first.z; bz <= last.z; ++bz)
            for (int by = first.y; by <= last.y; ++by)
                for (int bx = first.x; bx <= last.x; ++bx) {
                    // The window BrickRanges::compute reads: the brick and one voxel around it, within the volume.
                    const glm::ivec3 b(bx, by, bz);
                    const VoxelBox window { glm::max(b * bs - 1, glm::ivec3(0)), glm::min((b + 1) * bs, n - 1) };
                    if (!box.contains(window))
                        continue;
                    float lo = std::numeric_limits<float>::infinity();
                    float hi = -lo;
                    for (int z = window.lo.z; z <= window.hi.z; ++z)
                        for (int y = window.lo.y; y <= window.hi.y; ++y) {
                            const T *row = d + values->linearIndex(0, y - box.lo.y, z - box.lo.z) - box.lo.x;
                            for (int x = window.lo.x; x <= window.hi.x; ++x) {
                                const float v = float(row[x]);
                                lo = std::min(lo, v);
                                hi = std::max(hi, v);
                            }
                        }
                    const std::size_t i = std::size_t(m_ranges.index(bx, by, bz));
                    m_resampledRanges.lo[i] = lo;
                    m_resampledRanges.hi[i] = hi;
                }
    });
}

glm::vec3 OccupancyTexture::brickScale() const
{
    return m_volume ? glm::vec3(glm::dvec3(m_volume->dims()) / glm::dvec3(m_ranges.brickSize)) : glm::vec3(1.0f);
}

glm::vec3 OccupancyTexture::occScale() const
{
    return glm::vec3(1.0f) / glm::vec3(glm::max(m_ranges.count, glm::ivec3(1)));
}

glm::dvec3 OccupancyTexture::brickSizeMm() const
{
    return m_volume ? glm::dvec3(m_ranges.brickSize) * m_volume->geometry().spacing : glm::dvec3(1.0);
}

bool OccupancyTexture::update(GlFunctions &gl, const TfTable &table, std::uint64_t tableBake, BlendMode mode,
    double boundMargin, const DisplacementField *field, std::uint64_t fieldVersion, int iterations, double isoValue)
{
    if (mode == BlendMode::Average || mode == BlendMode::Isosurface)
        field = nullptr; // the renderer skips these only undeformed
    if (mode != BlendMode::Isosurface)
        isoValue = 0.0;
    const std::uint64_t fieldRevision = field ? fieldVersion * 64 + std::uint64_t(std::clamp(iterations, 1, 63)) : 0;
    const bool restChanged = m_dirty || m_tableBake != tableBake || m_mode != mode || m_boundMargin != boundMargin
        || m_isoValue != isoValue;
    if (!m_volume)
        return false;
    if (!restChanged && m_field == field && m_fieldRevision == fieldRevision)
        return m_id != 0;
    const bool projection = isProjection(mode);
    const bool maximum = mode == BlendMode::Maximum;
    if (restChanged) {
        const BrickRanges &ranges = m_useResampled ? m_resampledRanges : m_ranges;
        m_mode = mode;
        m_boundMargin = boundMargin;
        m_isoValue = isoValue;
        m_restBound.clear();
        if (mode == BlendMode::Composite) {
            m_rest = ranges.classify(table, glm::ivec3(0));
            m_restDistance = ranges.emptyDistance(m_rest);
        } else if (mode == BlendMode::Isosurface) {
            // A brick may be left out where every sample lies below the threshold as the shader compares them
            // (TF texture coordinates, u_iso), its largest raised by the margin for the GPU's rounding.
            const double n = double(table.size());
            const double iso = (table.coordinate(isoValue) + 0.5) / n;
            m_rest.assign(ranges.lo.size(), 255);
            for (std::size_t i = 0; i < m_rest.size(); ++i)
                if (ranges.lo[i] <= ranges.hi[i] && (table.coordinate(ranges.hi[i]) + 0.5) / n + boundMargin < iso)
                    m_rest[i] = 0;
            m_restDistance = ranges.emptyDistance(m_rest);
        } else if (projection) {
            m_rest = classifyRanges(table, ranges.lo, ranges.hi, mode);
            m_restDistance = ranges.emptyDistance(m_rest);
            m_restBound = sampleBounds(table, ranges.lo, ranges.hi, maximum, boundMargin);
        } else { // average: one brick at a time where every sample has the same value
            m_rest.assign(ranges.lo.size(), 255);
            m_restDistance.assign(ranges.lo.size(), 0);
            m_restBound.assign(ranges.lo.size(), 0.0f);
            const double n = double(table.size());
            for (std::size_t i = 0; i < m_rest.size(); ++i) {
                if (ranges.lo[i] != ranges.hi[i])
                    continue;
                // The shader adds the brick's samples as round(v * 2^16) each, v as the GPU computes it, within
                // the margin of this exact value: only where that rounding cannot go either way.
                const double q = (table.coordinate(ranges.lo[i]) + 0.5) / n * averageQuantum;
                const double frac = q - std::floor(q);
                if (q < 0.0 || q > averageQuantum || std::abs(frac - 0.5) <= boundMargin * averageQuantum)
                    continue;
                m_rest[i] = 0;
                m_restDistance[i] = 1;
                m_restBound[i] = float(std::floor(q + 0.5));
            }
        }
        m_deformedDistance.clear();
    }
    // Switching the deformation off and back on (the same field, unchanged) re-uploads the kept classification.
    const bool deformedStale
        = m_deformedDistance.empty() || m_deformedField != field || m_deformedRevision != fieldRevision;
    if (field && deformedStale) {
        // Samples outside the box (the ray bounds grow by at most max|u| + a voxel) look up the edge bricks.
        const double outside = double(field->maxMagnitude()) + m_volume->geometry().minSpacing();
        const std::vector<ReachBox> reach = brickReach(*field, m_ranges, brickSizeMm(), iterations, outside);
        const glm::dvec3 slack = 0.5 * m_volume->geometry().spacing;
        std::vector<std::uint8_t> classified;
        if (projection) {
            std::vector<float> lo, hi;
            gatherRanges(m_ranges, reach, brickSizeMm(), slack, outside, lo, hi);
            classified = classifyRanges(table, lo, hi, mode);
            m_deformedBound = sampleBounds(table, lo, hi, maximum, boundMargin);
        } else {
            classified = gatherOccupancy(m_ranges, m_rest, reach, brickSizeMm(), slack, outside);
        }
        m_deformedEmpty = classified.empty()
            ? 0.0
            : double(std::count(classified.begin(), classified.end(), std::uint8_t(0))) / double(classified.size());
        m_deformedDistance = m_ranges.emptyDistance(classified);
        m_deformedField = field;
        m_deformedRevision = fieldRevision;
    }
    m_field = field;
    m_fieldRevision = fieldRevision;
    m_emptyFraction = field
        ? m_deformedEmpty
        : (m_rest.empty() ? 0.0
                          : double(std::count(m_rest.begin(), m_rest.end(), std::uint8_t(0))) / double(m_rest.size()));
    const std::vector<std::uint8_t> &occ = field ? m_deformedDistance : m_restDistance;
    clearGlErrors(gl);
    if (!m_id) {
        m_id = createTexture3D(gl, GL_NEAREST);
    } else {
        gl.glBindTexture(GL_TEXTURE_3D, m_id);
    }
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    const glm::ivec3 c = m_ranges.count;
    if (projection || mode == BlendMode::Average) {
        const std::vector<float> &bound = field ? m_deformedBound : m_restBound;
        std::vector<float> texels(occ.size() * 2);
        for (std::size_t i = 0; i < occ.size(); ++i) {
            texels[2 * i] = float(occ[i]) / 255.0f;
            texels[2 * i + 1] = bound[i];
        }
        gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_RG32F, c.x, c.y, c.z, 0, GL_RG, GL_FLOAT, texels.data());
    } else {
        gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, c.x, c.y, c.z, 0, GL_RED, GL_UNSIGNED_BYTE, occ.data());
    }
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    m_allocationError = textureAllocationError(gl);
    if (!m_allocationError.isEmpty()) {
        release(gl); // the frame goes without skipping (the same image) and the next update tries again
        m_field = nullptr;
        m_fieldRevision = ~std::uint64_t(0);
        return false;
    }
    m_tableBake = tableBake;
    m_dirty = false;
    return true;
}

void OccupancyTexture::release(GlFunctions &gl)
{
    if (m_id)
        gl.glDeleteTextures(1, &m_id);
    m_id = 0;
    m_dirty = true;
}

} // namespace palpate
