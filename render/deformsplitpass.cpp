// SPDX-License-Identifier: MIT
#include "render/deformsplitpass.h"

#include "render/raycastprogram.h"

#include <QMatrix3x3>
#include <QVector3D>

namespace palpate {

void DeformSplitPass::setFaces(GlFunctions &gl, const std::vector<glm::vec3> &triangles)
{
    if (!m_vao) {
        gl.glGenVertexArrays(1, &m_vao);
        gl.glGenBuffers(1, &m_vbo);
        gl.glBindVertexArray(m_vao);
        gl.glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
        gl.glEnableVertexAttribArray(0);
        gl.glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(glm::vec3), nullptr);
        gl.glBindVertexArray(0);
    }
    gl.glBindBuffer(GL_ARRAY_BUFFER, m_vbo);
    gl.glBufferData(
        GL_ARRAY_BUFFER, GLsizeiptr(triangles.size() * sizeof(glm::vec3)), triangles.data(), GL_DYNAMIC_DRAW);
    gl.glBindBuffer(GL_ARRAY_BUFFER, 0);
    m_vertices = GLsizei(triangles.size());
}

bool DeformSplitPass::ensureFramebuffer(GlFunctions &gl, const QSize &size, QString *error)
{
    if (m_fbo && m_size == size)
        return true;
    if (!m_fbo) {
        gl.glGenFramebuffers(1, &m_fbo);
        gl.glGenTextures(1, &m_color);
        gl.glGenRenderbuffers(1, &m_depthStencil);
    }
    gl.glBindTexture(GL_TEXTURE_2D, m_color);
    gl.glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.width(), size.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
    gl.glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
    gl.glBindTexture(GL_TEXTURE_2D, 0);
    gl.glBindRenderbuffer(GL_RENDERBUFFER, m_depthStencil);
    gl.glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH24_STENCIL8, size.width(), size.height());
    gl.glBindRenderbuffer(GL_RENDERBUFFER, 0);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    gl.glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_color, 0);
    gl.glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_STENCIL_ATTACHMENT, GL_RENDERBUFFER, m_depthStencil);
    const GLenum status = gl.glCheckFramebufferStatus(GL_FRAMEBUFFER);
    if (status != GL_FRAMEBUFFER_COMPLETE) {
        if (error)
            *error = QStringLiteral("the stencil framebuffer is incomplete (status 0x%1)").arg(status, 0, 16);
        m_size = QSize();
        return false;
    }
    m_size = size;
    return true;
}

bool DeformSplitPass::ensureProgram(QString *error)
{
    if (m_program)
        return m_program->isLinked();
    m_program = std::make_unique<QOpenGLShaderProgram>();
    const QString vert = RaycastProgramCache::assemble(
        RaycastProgramCache::shaderPath(QStringLiteral("deformproxy.vert")), QString(), error);
    const QString frag = RaycastProgramCache::assemble(
        RaycastProgramCache::shaderPath(QStringLiteral("deformproxy.frag")), QString(), error);
    if (vert.isEmpty() || frag.isEmpty() || !m_program->addShaderFromSourceCode(QOpenGLShader::Vertex, vert)
        || !m_program->addShaderFromSourceCode(QOpenGLShader::Fragment, frag) || !m_program->link()) {
        if (error && !vert.isEmpty() && !frag.isEmpty())
            *error = QStringLiteral("the deformed region's shader failed to build: %1").arg(m_program->log());
        return false;
    }
    return true;
}

bool DeformSplitPass::begin(GlFunctions &gl, const QSize &size, const RayFrame &frame, QString *error)
{
    if (!ensureProgram(error) || !ensureFramebuffer(gl, size, error))
        return false;
    gl.glBindFramebuffer(GL_FRAMEBUFFER, m_fbo);
    gl.glViewport(0, 0, size.width(), size.height());
    gl.glStencilMask(0xff);
    gl.glClearStencil(0);
    gl.glClear(GL_STENCIL_BUFFER_BIT);
    gl.glEnable(GL_STENCIL_TEST);
    gl.glStencilFunc(GL_ALWAYS, 1, 0xff);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_REPLACE);
    gl.glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_FALSE);
    // Texture space to the ray caster's frame: the inverse of the matrix whose columns are right, up, forward.
    const glm::mat3 toFrame = glm::inverse(glm::mat3(frame.right, frame.up, frame.forward));
    QMatrix3x3 m;
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c)
            m(r, c) = toFrame[c][r];
    m_program->bind();
    m_program->setUniformValue("u_eye", QVector3D(frame.eye.x, frame.eye.y, frame.eye.z));
    m_program->setUniformValue("u_toFrame", m);
    m_program->setUniformValue("u_ortho", frame.orthographic);
    gl.glBindVertexArray(m_vao);
    if (m_vertices > 0)
        gl.glDrawArrays(GL_TRIANGLES, 0, m_vertices);
    gl.glBindVertexArray(0);
    m_program->release();
    gl.glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    gl.glStencilOp(GL_KEEP, GL_KEEP, GL_KEEP);
    gl.glStencilMask(0);
    return true;
}

void DeformSplitPass::selectDeformed(GlFunctions &gl)
{
    gl.glStencilFunc(GL_EQUAL, 1, 0xff);
}

void DeformSplitPass::selectUndeformed(GlFunctions &gl)
{
    gl.glStencilFunc(GL_EQUAL, 0, 0xff);
}

void DeformSplitPass::end(GlFunctions &gl, GLuint target)
{
    gl.glDisable(GL_STENCIL_TEST);
    gl.glStencilMask(0xff);
    gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, m_fbo);
    gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
    gl.glBlitFramebuffer(
        0, 0, m_size.width(), m_size.height(), 0, 0, m_size.width(), m_size.height(), GL_COLOR_BUFFER_BIT, GL_NEAREST);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, target);
}

void DeformSplitPass::release(GlFunctions &gl)
{
    if (m_fbo)
        gl.glDeleteFramebuffers(1, &m_fbo);
    if (m_color)
        gl.glDeleteTextures(1, &m_color);
    if (m_depthStencil)
        gl.glDeleteRenderbuffers(1, &m_depthStencil);
    if (m_vbo)
        gl.glDeleteBuffers(1, &m_vbo);
    if (m_vao)
        gl.glDeleteVertexArrays(1, &m_vao);
    m_fbo = m_color = m_depthStencil = m_vbo = m_vao = 0;
    m_vertices = 0;
    m_size = QSize();
    m_program.reset();
}

} // namespace palpate
