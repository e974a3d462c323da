// SPDX-License-Identifier: MIT
#include "render/tftexture.h"

namespace palpate {

bool TfTexture::update(
    GlFunctions &gl, const TransferFunction &tf, double lo, double hi, double opacityExponent, int size)
{
    if (m_id && m_tfRevision == tf.revision() && m_table.lo == lo && m_table.hi == (hi > lo ? hi : lo + 1.0)
        && m_table.opacityExponent == opacityExponent && m_table.size() == size)
        return false;
    const bool sameClasses = m_id && m_tfRevision == tf.revision() && m_table.lo == lo
        && m_table.hi == (hi > lo ? hi : lo + 1.0) && m_table.size() == size;
    m_table = bakeTfTable(tf, lo, hi, size, opacityExponent);
    if (!sameClasses)
        ++m_classKey;
    m_tfRevision = tf.revision();
    ++m_bakes;
    if (!m_id) {
        gl.glGenTextures(1, &m_id);
        gl.glBindTexture(GL_TEXTURE_1D, m_id);
        gl.glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
        gl.glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
        gl.glTexParameteri(GL_TEXTURE_1D, GL_TEXTURE_MAX_LEVEL, 0);
    } else {
        gl.glBindTexture(GL_TEXTURE_1D, m_id);
    }
    gl.glTexImage1D(GL_TEXTURE_1D, 0, GL_RGBA32F, m_table.size(), 0, GL_RGBA, GL_FLOAT, m_table.entries.data());
    gl.glBindTexture(GL_TEXTURE_1D, 0);
    return true;
}

void TfTexture::release(GlFunctions &gl)
{
    if (m_id)
        gl.glDeleteTextures(1, &m_id);
    m_id = 0;
}

} // namespace palpate
