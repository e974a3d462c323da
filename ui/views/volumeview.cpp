// SPDX-License-Identifier: MIT
#include "ui/views/volumeview.h"

#include "core/raycast/cpuraycaster.h"
#include "core/raycast/rayframe.h"

#include <QMouseEvent>
#include <QOpenGLContext>
#include <QWheelEvent>

#include <algorithm>

namespace palpate {

VolumeView::VolumeView(QWidget *parent) : QOpenGLWidget(parent)
{
    setObjectName(QStringLiteral("volumeView"));
    setMouseTracking(false);
    setFocusPolicy(Qt::StrongFocus);
    QSurfaceFormat f = format();
    f.setVersion(3, 3);
    f.setProfile(QSurfaceFormat::CoreProfile);
    setFormat(f);
    m_briefTimer.setSingleShot(true);
    m_briefTimer.setInterval(250);
    connect(&m_briefTimer, &QTimer::timeout, this, [this] { setInteracting(false); });
    connect(&m_renderer, &VolumeRenderer::noticeChanged, this, &VolumeView::setNotice);
    connect(&m_renderer, &VolumeRenderer::resampledReady, this, qOverload<>(&VolumeView::update));
    connect(this, &QOpenGLWidget::frameSwapped, this, &VolumeView::onFrameSwapped);
}

void VolumeView::onFrameSwapped()
{
    if (!m_frameClock.isValid())
        return;
    // On a software rasteriser (llvmpipe) the GL timer sees little of the work, which runs when the widget's
    // framebuffer is flushed for composition; the wall clock from paintGL to the swap sees all of it. The
    // level of detail follows whichever is larger, so it engages on every GL implementation.
    const double frameMs = std::max(double(m_frameClock.nsecsElapsed()) * 1e-6, m_frameGpuMs);
    m_frameClock.invalidate();
    Q_EMIT frameCompleted(frameMs);
    if (!m_lod.interacting())
        m_lod.fullFrameFinished(frameMs); // where the next interaction's level of detail starts from
    else if (m_lod.frameFinished(frameMs))
        update(); // the next frame uses the new level
}

VolumeView::~VolumeView()
{
    // ~QOpenGLWidget destroys the context after this destructor: the slot must not run on a half-destroyed view
    // (UBSan: downcast to VolumeView), so release here and disconnect.
    if (context())
        disconnect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VolumeView::cleanupGL);
    cleanupGL();
}

void VolumeView::cleanupGL()
{
    if (!m_renderer.isInitialized() || !context())
        return;
    makeCurrent();
    m_renderer.releaseGL();
    doneCurrent();
}

void VolumeView::setVolume(ConstVolumePtr volume)
{
    m_volume = std::move(volume);
    m_renderer.setVolume(m_volume);
    resetCamera();
}

void VolumeView::setTransferFunction(const TransferFunction &tf)
{
    m_tf = tf;
    m_renderer.setTransferFunction(tf);
    update();
}

void VolumeView::setDisplacementField(const DisplacementField *field)
{
    m_field = field;
    m_renderer.setDisplacementField(field);
    update();
}

void VolumeView::displacementChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax)
{
    m_renderer.displacementChanged(nodeMin, nodeMax);
    update();
}

void VolumeView::resetCamera()
{
    if (m_volume) {
        const VolumeGeometry &g = m_volume->geometry();
        const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
        m_camera.setStandardView(StandardView::Anterior, centre, 0.5 * glm::length(g.boxSizeMm()));
    }
    update();
}

void VolumeView::setStandardView(StandardView view)
{
    if (m_volume) {
        const VolumeGeometry &g = m_volume->geometry();
        m_camera.setStandardView(
            view, g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5), 0.5 * glm::length(g.boxSizeMm()));
    }
    update();
}

void VolumeView::setRenderSettings(const RenderSettings &settings)
{
    m_settings = settings;
    m_lod.setTargetMs(settings.targetFrameMs);
    Q_EMIT settingsChanged();
    update();
}

void VolumeView::setInteracting(bool interacting)
{
    if (interacting == m_lod.interacting())
        return;
    m_lod.setTargetMs(m_settings.targetFrameMs);
    m_lod.setInteracting(interacting);
    update(); // releasing refines to full quality
}

void VolumeView::interactBriefly()
{
    setInteracting(true);
    m_briefTimer.start();
}

void VolumeView::setInteraction(ViewInteraction *interaction)
{
    m_interaction = interaction;
}

void VolumeView::setNotice(const QString &notice)
{
    if (notice == m_notice)
        return;
    m_notice = notice;
    Q_EMIT noticeChanged(notice);
}

void VolumeView::initializeGL()
{
    // Connected before the renderer's own handler, so this one (with the widget's context current) runs first.
    connect(context(), &QOpenGLContext::aboutToBeDestroyed, this, &VolumeView::cleanupGL, Qt::DirectConnection);
    QString error;
    if (!m_renderer.initialize(&error)) {
        m_glFailure = error;
        setNotice(QStringLiteral("3D view unavailable: %1").arg(error));
        Q_EMIT glError(error);
    }
}

void VolumeView::resizeGL(int, int) { }

void VolumeView::paintGL()
{
    if (!m_renderer.isInitialized())
        return;
    m_frameClock.start();
    RenderSettings s = m_settings;
    s.lodResolutionScale = m_lod.resolutionScale();
    s.lodSampleScale = m_lod.sampleScale();
    // While the tissue is being dragged the field changes every frame, and rebuilding the deformed occupancy on
    // the CPU each time costs more than it saves; skipping never changes the image (tested), so leave it out
    // until the view refines. The inverse takes one Newton step fewer meanwhile (within a tenth of a voxel).
    // Otherwise the field holds still: the renderer resamples its region once and draws undeformed frames of it.
    s.resampleSettledDeformation = true;
    if (m_lod.interacting() && m_field && m_field->revision() != m_lastFieldRevision) {
        s.emptySpaceSkipping = false;
        s.inverseIterations = std::min(s.inverseIterations, s.interactiveInverseIterations);
        s.resampleSettledDeformation = false;
    }
    if (m_field)
        m_lastFieldRevision = m_field->revision();
    const QSize px = size() * devicePixelRatioF();
    if (!m_renderer.render(m_camera, s, px, defaultFramebufferObject()) && !m_renderer.lastError().isEmpty())
        Q_EMIT glError(m_renderer.lastError());
    m_frameGpuMs = m_renderer.lastGpuMs();
    if (m_frameGpuMs >= 0.0)
        Q_EMIT frameRendered(m_frameGpuMs);
}

void VolumeView::mousePressEvent(QMouseEvent *event)
{
    if (!interaction()->mousePress(*this, event))
        QOpenGLWidget::mousePressEvent(event);
}

void VolumeView::mouseMoveEvent(QMouseEvent *event)
{
    if (!interaction()->mouseMove(*this, event))
        QOpenGLWidget::mouseMoveEvent(event);
}

void VolumeView::mouseReleaseEvent(QMouseEvent *event)
{
    if (!interaction()->mouseRelease(*this, event))
        QOpenGLWidget::mouseReleaseEvent(event);
}

void VolumeView::wheelEvent(QWheelEvent *event)
{
    if (!interaction()->wheel(*this, event))
        QOpenGLWidget::wheelEvent(event);
}

Ray VolumeView::pixelRay(const QPointF &pos) const
{
    const double w = std::max(1, width());
    const double h = std::max(1, height());
    const glm::dvec2 ndc(pos.x() / w * 2.0 - 1.0, 1.0 - pos.y() / h * 2.0);
    return m_camera.rayThrough(ndc, w / h);
}

std::optional<glm::dvec3> VolumeView::rayEntry(const Ray &ray) const
{
    if (!m_volume)
        return std::nullopt;
    const double grow = m_field && !m_field->isEmpty() ? double(m_field->maxMagnitude()) : 0.0;
    return rayEntryPoint(m_volume->geometry(), ray, grow);
}

std::optional<glm::dvec3> VolumeView::pickFirstVisible(const QPointF &pos, float threshold) const
{
    if (!m_volume)
        return std::nullopt;
    const CpuRayCaster caster(m_volume, m_tf, m_settings, m_field);
    return caster.pickFirstVisible(pixelRay(pos), threshold);
}

} // namespace palpate
