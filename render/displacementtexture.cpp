// SPDX-License-Identifier: MIT
#include "render/displacementtexture.h"

#include "render/glallocationcheck.h"
#include "render/texture3d.h"

#include <algorithm>
#include <vector>

namespace palpate {

void DisplacementTexture::markDirty(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax)
{
    if (m_haveDirty) {
        m_dirtyMin = glm::min(m_dirtyMin, nodeMin);
        m_dirtyMax = glm::max(m_dirtyMax, nodeMax);
    } else {
        m_dirtyMin = nodeMin;
        m_dirtyMax = nodeMax;
        m_haveDirty = true;
    }
}

void DisplacementTexture::uploadBox(
    GlFunctions &gl, const DisplacementField &field, const glm::ivec3 &lo, const glm::ivec3 &hi)
{
    const glm::ivec3 size = hi - lo + 1;
    const std::size_t count = std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z);
    // Four channels each: llvmpipe samples four-channel float textures with aligned loads.
    std::vector<glm::vec4> a(count), b(count), c(count);
    std::size_t o = 0;
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x, ++o) {
                const glm::mat3 m = gradientCorrectionAt(field, x, y, z);
                a[o] = glm::vec4(field.at(field.nodeIndex(x, y, z)), m[0][0]);
                b[o] = glm::vec4(m[1][0], m[2][0], m[0][1], m[1][1]);
                c[o] = glm::vec4(m[2][1], m[0][2], m[1][2], m[2][2]);
            }
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    const std::pair<GLuint, const std::vector<glm::vec4> *> parts[]
        = { { m_id, &a }, { m_corrB, &b }, { m_corrC, &c } };
    for (const auto &[id, data] : parts) {
        gl.glBindTexture(GL_TEXTURE_3D, id);
        gl.glTexSubImage3D(GL_TEXTURE_3D, 0, lo.x, lo.y, lo.z, size.x, size.y, size.z, GL_RGBA, GL_FLOAT, data->data());
    }
    m_uploadedNodes += std::int64_t(count);
    ++m_version;
}

void DisplacementTexture::uploadStartBox(
    GlFunctions &gl, const DisplacementField &field, const glm::ivec3 &lo, const glm::ivec3 &hi)
{
    const std::vector<glm::vec3> &start = field.inverseStart();
    const glm::ivec3 size = hi - lo + 1;
    std::vector<glm::vec4> d(std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z));
    std::size_t o = 0;
    for (int z = lo.z; z <= hi.z; ++z)
        for (int y = lo.y; y <= hi.y; ++y)
            for (int x = lo.x; x <= hi.x; ++x, ++o)
                d[o] = glm::vec4(start[std::size_t(field.nodeIndex(x, y, z))], 0.0f);
    gl.glBindTexture(GL_TEXTURE_3D, m_start);
    gl.glTexSubImage3D(GL_TEXTURE_3D, 0, lo.x, lo.y, lo.z, size.x, size.y, size.z, GL_RGBA, GL_FLOAT, d.data());
}

void DisplacementTexture::uploadCellDistance(GlFunctions &gl)
{
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    for (bool shading : { false, true }) {
        const glm::ivec3 c = m_cells.marchCount;
        gl.glBindTexture(GL_TEXTURE_3D, cellDistance(shading));
        gl.glTexSubImage3D(
            GL_TEXTURE_3D, 0, 0, 0, 0, c.x, c.y, c.z, GL_RED, GL_UNSIGNED_BYTE, m_cells.marks(shading).distance.data());
    }
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
}

bool DisplacementTexture::sync(GlFunctions &gl, const DisplacementField *field)
{
    if (!field || field->isEmpty()) {
        // Keep the textures and what they hold: switching back to the same, unchanged field uploads nothing.
        // Pending dirty boxes stay pending.
        return false;
    }
    const bool sameGrid = m_id && m_field == field && m_nodes == field->nodes();
    if (sameGrid && m_revision == field->revision() && !m_haveDirty)
        return m_active;
    if (!m_id) {
        clearGlErrors(gl);
        m_id = createTexture3D(gl, GL_LINEAR);
        m_corrB = createTexture3D(gl, GL_LINEAR);
        m_corrC = createTexture3D(gl, GL_LINEAR);
        m_start = createTexture3D(gl, GL_LINEAR);
        m_cellDistanceShaded = createTexture3D(gl, GL_NEAREST);
        m_cellDistanceUnshaded = createTexture3D(gl, GL_NEAREST);
    }
    const glm::ivec3 n = field->nodes();
    const float oldMaxMagnitude = sameGrid ? m_maxMagnitude : 0.0f;
    const float newMaxMagnitude = field->maxMagnitude();
    glm::ivec3 startLo(0), startHi(n - 1);
    if (!sameGrid) {
        for (GLuint id : { m_id, m_corrB, m_corrC, m_start }) {
            gl.glBindTexture(GL_TEXTURE_3D, id);
            gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, n.x, n.y, n.z, 0, GL_RGBA, GL_FLOAT, nullptr);
        }
        const glm::ivec3 march = DeformedCells::marchCountFor(glm::max(n - 1, glm::ivec3(1))); // DeformedCells::count
        for (GLuint id : { m_cellDistanceShaded, m_cellDistanceUnshaded }) {
            gl.glBindTexture(GL_TEXTURE_3D, id);
            gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_R8, march.x, march.y, march.z, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
        }
        const QString failure = textureAllocationError(gl);
        if (!failure.isEmpty()) {
            // Drawn undeformed meanwhile (the renderer says so); the next sync tries again.
            m_allocationError = QStringLiteral("the %1×%2×%3 deformation grid's textures could not be allocated (%4)")
                                    .arg(n.x)
                                    .arg(n.y)
                                    .arg(n.z)
                                    .arg(failure);
            gl.glBindTexture(GL_TEXTURE_3D, 0);
            release(gl);
            m_active = false;
            return false;
        }
        m_allocationError.clear();
        uploadBox(gl, *field, glm::ivec3(0), n - 1);
    } else if (m_haveDirty) {
        // C at a node takes its neighbours' u: the nodes next to the changed box change too.
        const glm::ivec3 lo = glm::clamp(m_dirtyMin - 1, glm::ivec3(0), n - 1);
        const glm::ivec3 hi = glm::clamp(m_dirtyMax + 1, glm::ivec3(0), n - 1);
        if (glm::all(glm::lessThanEqual(m_dirtyMin, m_dirtyMax))) {
            uploadBox(gl, *field, lo, hi);
            // |s(y)| = |u(phi^-1(y))|: s changes only within the largest displacement (before or after) of the
            // cells around the changed nodes.
            const glm::ivec3 reach = glm::ivec3(glm::ceil(glm::dvec3(double(std::max(oldMaxMagnitude, newMaxMagnitude)))
                                         / field->nodeSpacingMm()))
                + 1;
            startLo = glm::clamp(m_dirtyMin - reach, glm::ivec3(0), n - 1);
            startHi = glm::clamp(m_dirtyMax + reach, glm::ivec3(0), n - 1);
        } else {
            startHi = glm::ivec3(-1);
        }
    } else {
        uploadBox(gl, *field, glm::ivec3(0), n - 1); // values changed without a dirty box: send everything
    }
    m_cells = deformedCells(*field);
    uploadCellDistance(gl);
    if (glm::all(glm::lessThanEqual(startLo, startHi))) // RGBA, w unused: llvmpipe's aligned four-channel loads
        uploadStartBox(gl, *field, startLo, startHi);
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    m_field = field;
    m_nodes = n;
    m_revision = field->revision();
    m_haveDirty = false;
    m_maxMagnitude = newMaxMagnitude;
    outwardExtentMm(*field, m_outwardLo, m_outwardHi);
    m_active = m_maxMagnitude > 0.0f; // a zero field takes the undeformed shader: identical images
    return m_active;
}

void DisplacementTexture::release(GlFunctions &gl)
{
    for (GLuint *id : { &m_id, &m_corrB, &m_corrC, &m_start, &m_cellDistanceShaded, &m_cellDistanceUnshaded }) {
        if (*id)
            gl.glDeleteTextures(1, id);
        *id = 0;
    }
    m_field = nullptr;
    m_nodes = glm::ivec3(0);
}

} // namespace palpate
