// SPDX-License-Identifier: MIT
#pragma once

#include "render/volumerenderer.h"

#include <QImage>
#include <QSize>

#include <memory>

class QOffscreenSurface;
class QOpenGLContext;
class QOpenGLFramebufferObject;

namespace palpate {

// Renders without a window: its own OpenGL 3.3 core context on a QOffscreenSurface, into a framebuffer
// object. Used by `palpate --render`, the GL tests and palpate-bench. Needs a QGuiApplication.
class OffscreenRenderer
{
public:
    OffscreenRenderer();
    ~OffscreenRenderer();

    bool create(const QSize &size, QString *error = nullptr);
    bool isValid() const { return m_fbo != nullptr; }
    VolumeRenderer &renderer() { return *m_renderer; }
    QSize size() const { return m_size; }

    // Draws one frame and waits for it (glFinish); false with *error set on failure.
    bool draw(const Camera &camera, const RenderSettings &settings, QString *error = nullptr);
    QImage image(); // the last frame, RGB32
    void makeCurrent();
    void finish();

private:
    std::unique_ptr<QOffscreenSurface> m_surface;
    std::unique_ptr<QOpenGLContext> m_context;
    std::unique_ptr<QOpenGLFramebufferObject> m_fbo;
    std::unique_ptr<VolumeRenderer> m_renderer;
    QSize m_size;
};

// One image, for the command line: `palpate --render out.png [--size WxH] [--view anterior] [--blend mip] FILE`.
// `field`, when given, deforms the volume (palpate --strokes ... --render).
QImage renderOffscreen(ConstVolumePtr volume, const TransferFunction &tf, const Camera &camera,
    const RenderSettings &settings, QSize size, QString *error, const DisplacementField *field = nullptr);

} // namespace palpate
