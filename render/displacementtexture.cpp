// SPDX-License-Identifier: MIT
#include "render/displacementtexture.h"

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

void DisplacementTexture::uploadBox(GlFunctions &gl, const DisplacementField &field, const glm::ivec3 &lo, const glm::ivec3 &hi)
{
    const glm::ivec3 size = hi - lo + 1;
    // Padded to RGBA: llvmpipe samples four-channel float textures with aligned loads.
    std::vector<glm::vec4> buf(std::size_t(size.x) * std::size_t(size.y) * std::size_t(size.z));
    std::size_t o = 0;
    for (int c = lo.z; c <= hi.z; ++c)
        for (int b = lo.y; b <= hi.y; ++b)
            for (int a = lo.x; a <= hi.x; ++a)
                buf[o++] = glm::vec4(field.at(field.nodeIndex(a, b, c)), 0.0f);
    gl.glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    gl.glTexSubImage3D(GL_TEXTURE_3D, 0, lo.x, lo.y, lo.z, size.x, size.y, size.z, GL_RGBA, GL_FLOAT, buf.data());
    m_uploadedNodes += std::int64_t(buf.size());
    ++m_version;
}

bool DisplacementTexture::sync(GlFunctions &gl, const DisplacementField *field)
{
    if (!field || field->isEmpty()) {
        m_field = field;
        m_active = false;
        m_haveDirty = false;
        return false;
    }
    const bool sameGrid = m_id && m_field == field && m_nodes == field->nodes();
    if (sameGrid && m_revision == field->revision() && !m_haveDirty)
        return m_active;
    if (!m_id) {
        gl.glGenTextures(1, &m_id);
        gl.glBindTexture(GL_TEXTURE_3D, m_id);
        gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        for (GLenum wrap : {GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T, GL_TEXTURE_WRAP_R})
            gl.glTexParameteri(GL_TEXTURE_3D, wrap, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_3D, GL_TEXTURE_MAX_LEVEL, 0);
    } else {
        gl.glBindTexture(GL_TEXTURE_3D, m_id);
    }
    const glm::ivec3 n = field->nodes();
    if (!sameGrid) {
        gl.glTexImage3D(GL_TEXTURE_3D, 0, GL_RGBA32F, n.x, n.y, n.z, 0, GL_RGBA, GL_FLOAT, nullptr);
        uploadBox(gl, *field, glm::ivec3(0), n - 1);
    } else if (m_haveDirty) {
        const glm::ivec3 lo = glm::clamp(m_dirtyMin, glm::ivec3(0), n - 1);
        const glm::ivec3 hi = glm::clamp(m_dirtyMax, glm::ivec3(0), n - 1);
        if (glm::all(glm::lessThanEqual(lo, hi)))
            uploadBox(gl, *field, lo, hi);
    } else {
        uploadBox(gl, *field, glm::ivec3(0), n - 1); // values changed without a dirty box: send everything
    }
    gl.glBindTexture(GL_TEXTURE_3D, 0);
    m_field = field;
    m_nodes = n;
    m_revision = field->revision();
    m_haveDirty = false;
    m_maxMagnitude = field->maxMagnitude();
    m_active = m_maxMagnitude > 0.0f; // a zero field takes the undeformed shader: identical images
    return m_active;
}

void DisplacementTexture::release(GlFunctions &gl)
{
    if (m_id)
        gl.glDeleteTextures(1, &m_id);
    m_id = 0;
    m_field = nullptr;
    m_nodes = glm::ivec3(0);
}

} // namespace palpate
