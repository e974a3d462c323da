// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/camera.h"
#include "core/raycast/rendersettings.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"
#include "render/lodcontroller.h"
#include "render/volumerenderer.h"
#include "ui/tools/orbitinteraction.h"

#include <QElapsedTimer>
#include <QOpenGLWidget>
#include <QTimer>

#include <optional>

namespace palpate {

// The 3D view: a QOpenGLWidget that only forwards to VolumeRenderer (initializeGL/resizeGL/paintGL) and
// its input to the current ViewInteraction. Holds the camera and render settings, and runs the interactive
// level of detail from the renderer's GPU timer while the user interacts.
class VolumeView : public QOpenGLWidget
{
    Q_OBJECT
public:
    explicit VolumeView(QWidget *parent = nullptr);
    ~VolumeView() override;

    void setVolume(ConstVolumePtr volume); // also frames the camera on it
    ConstVolumePtr volume() const { return m_volume; }
    void setTransferFunction(const TransferFunction &tf);
    const TransferFunction &transferFunction() const { return m_tf; }
    // Not owned; keep it alive while set. Call displacementChanged() after each operation.
    void setDisplacementField(const DisplacementField *field);
    const DisplacementField *displacementField() const { return m_field; }

    Camera &camera() { return m_camera; }
    const Camera &camera() const { return m_camera; }
    void cameraChanged() { update(); } // after editing camera()
    void resetCamera(); // the anterior view, superior up, framing the volume: how a view opens (Home)
    void setStandardView(StandardView view);

    RenderSettings &renderSettings() { return m_settings; }
    const RenderSettings &renderSettings() const { return m_settings; }
    void setRenderSettings(const RenderSettings &settings); // emits settingsChanged()
    void applySettings()
    {
        Q_EMIT settingsChanged();
        update();
    } // after editing renderSettings() in place

    // LOD on while true (reduced resolution / sample rate from the measured frame time); full quality on false.
    void setInteracting(bool interacting);
    bool interacting() const { return m_lod.interacting(); }
    const LodController &levelOfDetail() const { return m_lod; }
    void interactBriefly(); // interacting for a moment (wheel zoom), then refine

    // Not owned; null restores the default orbit/pan/zoom.
    void setInteraction(ViewInteraction *interaction);
    ViewInteraction *interaction() const
    {
        return m_interaction ? m_interaction : const_cast<OrbitInteraction *>(&m_orbit);
    }

    QString notice() const { return m_notice; }
    VolumeRenderer &renderer() { return m_renderer; }

    // Picking for the tools, in LPS millimetres. pos is in widget (logical) pixels.
    Ray pixelRay(const QPointF &pos) const;
    std::optional<glm::dvec3> rayEntry(const Ray &ray) const; // into the box grown by the largest displacement
    // The first point under the cursor where the composite opacity reaches `threshold`, in the deformed volume
    // with the screen's TF, crop and clip (the CPU reference, so it is exactly what the shader shows).
    std::optional<glm::dvec3> pickFirstVisible(const QPointF &pos, float threshold = 0.5f) const;

public Q_SLOTS:
    void displacementChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax);

Q_SIGNALS:
    void settingsChanged();
    void frameRendered(double gpuMs);
    // Wall-clock cost of a frame from paintGL to its swap (at least the GPU time): what the level of detail holds.
    void frameCompleted(double frameMs);
    void noticeChanged(const QString &notice);
    void glError(const QString &message);

protected:
    void initializeGL() override;
    void resizeGL(int w, int h) override;
    void paintGL() override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;

private:
    void cleanupGL();
    void onFrameSwapped();
    void setNotice(const QString &notice);

    VolumeRenderer m_renderer;
    ConstVolumePtr m_volume;
    TransferFunction m_tf;
    const DisplacementField *m_field = nullptr;
    Camera m_camera;
    RenderSettings m_settings;
    LodController m_lod;
    OrbitInteraction m_orbit;
    ViewInteraction *m_interaction = nullptr;
    QTimer m_briefTimer;
    QElapsedTimer m_frameClock; // paintGL start to frameSwapped: what the frame really cost
    double m_frameGpuMs = -1.0;
    std::uint64_t m_lastFieldRevision = 0;
    QString m_notice;
    QString m_glFailure;
};

} // namespace palpate
