// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/rayframe.h"
#include "render/glfunctions.h"

#include <QOpenGLShaderProgram>
#include <QSize>
#include <QString>

#include <glm/glm.hpp>

#include <memory>
#include <vector>

namespace palpate {

// A deformed frame drawn in two parts: the pixels whose ray can meet a deformed cell run the deformed shader,
// the others the same shader without its deformed stretch (RaycastFeatures::deformOutside), which is exact for
// them. The deformed region's surface (core/raycast/deformedregionfaces.h) is rasterized into a stencil first,
// so the GPU (llvmpipe too) rejects each pixel of the other part before its shader runs, and those pixels skip
// the search for their deformed stretch and its loops. Both parts write one framebuffer of the pass's own (the
// target may have no stencil), which end() copies into the target.
class DeformSplitPass
{
public:
    // The region's faces, three vertices per triangle (texture space); kept until replaced.
    void setFaces(GlFunctions &gl, const std::vector<glm::vec3> &triangles);
    std::int64_t triangleCount() const { return m_vertices / 3; }

    // Binds the pass's framebuffer of `size` (made or resized on demand) and marks the stencil where the faces
    // cover for the camera of `frame`. False, with *error set, when the framebuffer or the program cannot be
    // made: the caller then draws in one pass.
    bool begin(GlFunctions &gl, const QSize &size, const RayFrame &frame, QString *error);
    void selectDeformed(GlFunctions &gl); // what draws next reaches the covered pixels only
    void selectUndeformed(GlFunctions &gl); // ... the others only
    // Copies the colour into framebuffer `target` (same size) and leaves it bound, the stencil test off.
    void end(GlFunctions &gl, GLuint target);

    void release(GlFunctions &gl);

private:
    bool ensureFramebuffer(GlFunctions &gl, const QSize &size, QString *error);
    bool ensureProgram(QString *error);

    GLuint m_fbo = 0;
    GLuint m_color = 0;
    GLuint m_depthStencil = 0;
    QSize m_size;
    GLuint m_vao = 0;
    GLuint m_vbo = 0;
    GLsizei m_vertices = 0;
    std::unique_ptr<QOpenGLShaderProgram> m_program;
};

} // namespace palpate
