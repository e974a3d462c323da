// SPDX-License-Identifier: MIT
#include "render/offscreenrenderer.h"

#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLFramebufferObject>
#include <QOpenGLFunctions>

namespace palpate {

OffscreenRenderer::OffscreenRenderer() = default;

OffscreenRenderer::~OffscreenRenderer()
{
    if (m_context && m_surface && m_context->makeCurrent(m_surface.get())) {
        m_renderer.reset(); // frees GL objects while current
        m_fbo.reset();
        m_context->doneCurrent();
    }
}

bool OffscreenRenderer::create(const QSize &size, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        m_fbo.reset();
        return false;
    };
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSamples(0);
    m_context = std::make_unique<QOpenGLContext>();
    m_context->setFormat(format);
    if (!m_context->create())
        return fail(QStringLiteral("cannot create an OpenGL 3.3 core context"));
    m_surface = std::make_unique<QOffscreenSurface>();
    m_surface->setFormat(m_context->format());
    m_surface->create();
    if (!m_surface->isValid() || !m_context->makeCurrent(m_surface.get()))
        return fail(QStringLiteral("cannot make an offscreen OpenGL surface current"));
    QOpenGLFramebufferObjectFormat fboFormat;
    fboFormat.setAttachment(QOpenGLFramebufferObject::NoAttachment);
    fboFormat.setInternalTextureFormat(GL_RGBA8);
    m_fbo = std::make_unique<QOpenGLFramebufferObject>(size, fboFormat);
    if (!m_fbo->isValid())
        return fail(QStringLiteral("cannot create a %1×%2 framebuffer").arg(size.width()).arg(size.height()));
    m_size = size;
    m_renderer = std::make_unique<VolumeRenderer>();
    QString why;
    if (!m_renderer->initialize(&why))
        return fail(why);
    return true;
}

void OffscreenRenderer::makeCurrent()
{
    if (m_context)
        m_context->makeCurrent(m_surface.get());
}

void OffscreenRenderer::finish()
{
    if (m_context)
        m_context->functions()->glFinish();
}

bool OffscreenRenderer::draw(const Camera &camera, const RenderSettings &settings, QString *error)
{
    if (!isValid()) {
        if (error)
            *error = QStringLiteral("offscreen renderer not created");
        return false;
    }
    makeCurrent();
    const bool ok = m_renderer->render(camera, settings, m_size, m_fbo->handle());
    finish();
    if (!ok && error)
        *error = m_renderer->lastError();
    return ok;
}

QImage OffscreenRenderer::image()
{
    if (!isValid())
        return {};
    makeCurrent();
    return m_fbo->toImage(true).convertToFormat(QImage::Format_RGB32);
}

QImage renderOffscreen(ConstVolumePtr volume, const TransferFunction &tf, const Camera &camera,
    const RenderSettings &settings, QSize size, QString *error, const DisplacementField *field)
{
    OffscreenRenderer r;
    if (!r.create(size, error))
        return {};
    r.renderer().setVolume(std::move(volume));
    r.renderer().setTransferFunction(tf);
    if (field)
        r.renderer().setDisplacementField(field);
    if (!r.draw(camera, settings, error))
        return {};
    return r.image();
}

} // namespace palpate
