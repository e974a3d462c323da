// SPDX-License-Identifier: MIT
#include "render/occupancytexture.h"

#include "core/raycast/deformedoccupancy.h"
#include "render/glallocationcheck.h"
#include "render/texture3d.h"

#include <algorithm>

namespace palpate {

void OccupancyTexture::setVolume(const ConstVolumePtr &sampled)
{
    m_volume = sampled;
    m_ranges
        = sampled ? BrickRanges::compute(*sampled, BrickRanges::defaultBrickSize(sampled->dims())) : BrickRanges {};
    m_dirty = true;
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

bool OccupancyTexture::update(GlFunctions &gl, const TfTable &table, std::uint64_t tableBake,
    const DisplacementField *field, std::uint64_t fieldVersion, int iterations)
{
    const std::uint64_t fieldRevision = field ? fieldVersion * 64 + std::uint64_t(std::clamp(iterations, 1, 63)) : 0;
    const bool restChanged = m_dirty || m_tableBake != tableBake;
    if (!m_volume)
        return false;
    if (!restChanged && m_field == field && m_fieldRevision == fieldRevision)
        return m_id != 0;
    if (restChanged) {
        m_rest = m_ranges.classify(table, glm::ivec3(0));
        m_restDistance = m_ranges.emptyDistance(m_rest);
        m_deformedDistance.clear();
    }
    // Switching the deformation off and back on (the same field, unchanged) re-uploads the kept classification.
    const bool deformedStale
        = m_deformedDistance.empty() || m_deformedField != field || m_deformedRevision != fieldRevision;
    if (field && deformedStale) {
        // Samples outside the box (the ray bounds grow by at most max|u| + a voxel) look up the edge bricks.
        const double outside = double(field->maxMagnitude()) + m_volume->geometry().minSpacing();
        const std::vector<ReachBox> reach = brickReach(*field, m_ranges, brickSizeMm(), iterations, outside);
        const std::vector<std::uint8_t> classified
            = gatherOccupancy(m_ranges, m_rest, reach, brickSizeMm(), 0.5 * m_volume->geometry().spacing, outside);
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
    gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, c.x, c.y, c.z, 0, GL_RED, GL_UNSIGNED_BYTE, occ.data());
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
