// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/camera.h"
#include "core/raycast/rendersettings.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"
#include "render/deformsplitpass.h"
#include "render/displacementtexture.h"
#include "render/gputimer.h"
#include "render/neighbourtextures.h"
#include "render/occupancytexture.h"
#include "render/raycastprogram.h"
#include "render/resampleddeformation.h"
#include "render/tftexture.h"
#include "render/volumetexture.h"

#include <QObject>
#include <QSize>

class QOpenGLContext;

namespace palpate {

// The GPU ray caster, independent of any widget (STYLE.md item 3): a QOpenGLWidget, an offscreen surface or
// the benchmark create a context, call initialize() with it current, then render() into a framebuffer.
// Resources are freed on releaseGL() or when the context announces its destruction.
class VolumeRenderer : public QObject
{
    Q_OBJECT
public:
    static constexpr std::int64_t defaultTextureBudget = std::int64_t(1) << 30; // 1 GiB of volume texture
    // The shading speed-up's extra textures (8 texels per voxel); above this, shading takes seven fetches.
    static constexpr std::int64_t defaultNeighbourBudget = std::int64_t(2) << 30;

    explicit VolumeRenderer(QObject *parent = nullptr);
    ~VolumeRenderer() override;

    bool initialize(QString *error = nullptr); // in the current context (OpenGL 3.3 core)
    bool isInitialized() const { return m_gl != nullptr; }
    void releaseGL(); // with the context current

    void setVolume(ConstVolumePtr volume);
    void setTransferFunction(const TransferFunction &tf);
    // Not owned; the caller keeps it alive until replaced by another (or null).
    void setDisplacementField(const DisplacementField *field);
    // After an operation changed nodes [nodeMin, nodeMax] (inclusive): only that box is uploaded.
    void displacementChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax);
    void setTextureBudget(std::int64_t bytes);
    void setNeighbourBudget(std::int64_t bytes); // 0 turns the two-fetch shading off (tests compare both)
    bool usingNeighbourTextures() const { return m_neighbours.valid(); }

    // Deformed frames in two parts, the deformed shader only where a ray can meet a deformed cell
    // (render/deformsplitpass.h); on by default. Off draws every pixel with the deformed shader (tests compare).
    void setDeformSplit(bool on) { m_deformSplit = on; }
    // Whether the last frame was drawn in two parts, and the deformed region's triangles it rasterized.
    bool lastFrameSplit() const { return m_lastFrameSplit; }
    std::int64_t deformedRegionTriangles() const { return m_split.triangleCount(); }

    // Whether the last frame drew the deformation from its resampling (RenderSettings::resampleSettledDeformation),
    // and that resampling's voxels and the time it took (0 when it was kept from an earlier frame).
    bool lastFrameResampled() const { return m_lastFrameResampled; }
    const VoxelBox &resampledBox() const { return m_resampled.box(); }
    double lastResampleMs() const { return m_lastFrameResampled ? m_resampled.lastResampleMs() : 0.0; }

    // Renders into framebuffer `fbo` (0 = default) of size `viewport` in device pixels.
    bool render(const Camera &camera, const RenderSettings &settings, const QSize &viewport, GLuint fbo);

    double lastGpuMs() const { return m_timer.lastMs(); } // the previous frame's GPU time, -1 when unknown
    // What the view should say about what it cannot show as asked: a downsampled volume, a deformation or the
    // skipping left out for want of GPU memory. Empty when all is shown.
    QString notice() const;
    QString lastError() const { return m_error; }
    ConstVolumePtr volume() const { return m_volume; }
    ConstVolumePtr sampledVolume() const { return m_volumeTexture.sampled(); }
    const TransferFunction &transferFunction() const { return m_tf; }
    const DisplacementField *displacementField() const { return m_field; }
    std::uint64_t tfBakeCount() const { return m_tfTexture.bakeCount(); }
    std::int64_t uploadedDisplacementNodes() const { return m_fieldTexture.uploadedNodes(); }
    double emptyBrickFraction() const { return m_occupancy.emptyFraction(); }
    // Share of the field's cells where samples can move at all (DeformedCells; the rest are provably undeformed).
    double deformedCellFraction(bool shading = true) const
    {
        return m_fieldTexture.cells().marks(shading).markedFraction();
    }

Q_SIGNALS:
    void noticeChanged(const QString &notice);
    // A large deformed region was resampled on a worker thread (render/resampleddeformation.h): the next frame of the
    // same field can use it.
    void resampledReady();

private:
    bool syncVolume();
    // Returns the frame the uniforms describe.
    RayFrame setUniforms(QOpenGLShaderProgram &p, const Camera &camera, const RenderSettings &s, const QSize &size,
        bool deform, bool skipping);
    // Both parts of a split deformed frame into `target`; false (nothing drawn) when the pass cannot be made.
    bool drawSplit(QOpenGLShaderProgram &deformed, const RaycastFeatures &features, const RayFrame &frame,
        const Camera &camera, const RenderSettings &settings, const QSize &size, bool skipping, GLuint target);
    GLuint lodFramebuffer(const QSize &size);
    void onContextDestroyed();

    GlFunctions *m_gl = nullptr;
    QOpenGLContext *m_context = nullptr;
    ConstVolumePtr m_volume;
    TransferFunction m_tf;
    const DisplacementField *m_field = nullptr;
    std::int64_t m_budget = defaultTextureBudget;
    bool m_volumeDirty = true;
    QString m_error;
    QString m_gpuNotice;
    void setGpuNotice(const QString &notice);

    VolumeTexture m_volumeTexture;
    TfTexture m_tfTexture;
    OccupancyTexture m_occupancy;
    NeighbourTextures m_neighbours;
    std::int64_t m_neighbourBudget = defaultNeighbourBudget;
    DisplacementTexture m_fieldTexture;
    ResampledDeformation m_resampled { m_volumeTexture, m_occupancy, m_neighbours };
    bool m_lastFrameResampled = false;
    RaycastProgramCache m_programs;
    GpuTimer m_timer;
    GLuint m_vao = 0;
    DeformSplitPass m_split;
    bool m_deformSplit = true;
    bool m_lastFrameSplit = false;
    struct SplitFacesKey // what the split pass's faces were made for
    {
        std::uint64_t fieldVersion = 0;
        bool shading = false;
        glm::vec3 boundsMin { 0.0f };
        glm::vec3 boundsMax { 0.0f };
        bool operator==(const SplitFacesKey &) const = default;
    };
    SplitFacesKey m_splitFaces;
    GLuint m_lodFbo = 0;
    GLuint m_lodColor = 0;
    QSize m_lodSize;
    int m_tableSize = 4096;
};

} // namespace palpate
