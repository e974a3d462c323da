// SPDX-License-Identifier: MIT
#include "render/volumerenderer.h"

#include "core/raycast/deformedregionfaces.h"

#include "core/raycast/rayframe.h"

#include <QLoggingCategory>
#include <QOffscreenSurface>
#include <QOpenGLContext>
#include <QOpenGLVersionFunctionsFactory>

#include <algorithm>
#include <cmath>

Q_LOGGING_CATEGORY(lcRenderer, "palpate.render.renderer")

namespace palpate {

namespace {
enum TextureUnit {
    VolumeUnit = 0,
    TfUnit = 1,
    OccupancyUnit = 2,
    FieldUnit = 3,
    PlusUnit = 4,
    MinusUnit = 5,
    CorrBUnit = 6,
    CorrCUnit = 7,
    StartUnit = 8,
    CellDistanceUnit = 9
};

QVector3D qv(const glm::vec3 &v)
{
    return QVector3D(v.x, v.y, v.z);
}

// Texel value -> TF texture coordinate (u + 0.5) / N with u = (v - lo) / (hi - lo) * (N - 1): scale and offset.
void tfCoordinateMapping(const TfTable &t, const VolumeTexture &volume, double &scale, double &offset)
{
    const double n = double(t.size());
    const double alpha = (n - 1.0) / ((t.hi - t.lo) * n);
    const double beta = (-t.lo * (n - 1.0) / (t.hi - t.lo) + 0.5) / n;
    scale = double(volume.valueScale()) * alpha;
    offset = double(volume.valueOffset()) * alpha + beta;
}

// Which blend modes skip, and when (resources/shaders/blend_*.glsl says what each may leave out). The average's
// constant bricks and the isosurface's bricks below its threshold are classified on the rest ranges, which hold
// where a sample reads V(y): undeformed (or resampled) only.
bool modeSkips(BlendMode mode, bool deformed)
{
    switch (mode) {
    case BlendMode::Composite:
    case BlendMode::Maximum:
    case BlendMode::Minimum:
        return true;
    case BlendMode::Average:
    case BlendMode::Isosurface:
        return !deformed;
    }
    return false;
}
} // namespace

VolumeRenderer::VolumeRenderer(QObject *parent) : QObject(parent)
{
    connect(&m_resampled.ready(), &QFutureWatcherBase::finished, this, &VolumeRenderer::resampledReady);
}

VolumeRenderer::~VolumeRenderer()
{
    if (m_gl && QOpenGLContext::currentContext() == m_context)
        releaseGL();
}

bool VolumeRenderer::initialize(QString *error)
{
    QOpenGLContext *ctx = QOpenGLContext::currentContext();
    auto fail = [&](const QString &why) {
        m_error = why;
        if (error)
            *error = why;
        return false;
    };
    if (!ctx)
        return fail(QStringLiteral("no current OpenGL context"));
    auto *gl = QOpenGLVersionFunctionsFactory::get<GlFunctions>(ctx);
    if (!gl || !gl->initializeOpenGLFunctions())
        return fail(QStringLiteral("OpenGL 3.3 core is not available (have %1.%2)")
                        .arg(ctx->format().majorVersion())
                        .arg(ctx->format().minorVersion()));
    m_gl = gl;
    m_context = ctx;
    connect(ctx, &QOpenGLContext::aboutToBeDestroyed, this, &VolumeRenderer::onContextDestroyed, Qt::DirectConnection);
    GLint maxTex = 4096;
    m_gl->glGetIntegerv(GL_MAX_TEXTURE_SIZE, &maxTex);
    m_tableSize = std::min(4096, int(maxTex));
    m_gl->glGenVertexArrays(1, &m_vao);
    m_volumeDirty = true;
    qCDebug(lcRenderer) << "initialised on" << reinterpret_cast<const char *>(m_gl->glGetString(GL_RENDERER));
    return true;
}

void VolumeRenderer::onContextDestroyed()
{
    // The signal comes with the context still alive but maybe not current; make it current on a throwaway surface.
    if (!m_gl)
        return;
    if (QOpenGLContext::currentContext() == m_context) {
        releaseGL();
        return;
    }
    QOffscreenSurface surface;
    surface.setFormat(m_context->format());
    surface.create();
    if (m_context->makeCurrent(&surface)) {
        releaseGL();
        m_context->doneCurrent();
    } else {
        m_gl = nullptr; // cannot free; the context takes its objects with it
    }
}

void VolumeRenderer::releaseGL()
{
    if (!m_gl)
        return;
    m_volumeTexture.release(*m_gl);
    m_tfTexture.release(*m_gl);
    m_occupancy.release(*m_gl);
    m_fieldTexture.release(*m_gl);
    m_neighbours.release(*m_gl);
    m_resampled.forget();
    m_programs.clear();
    m_timer.release(*m_gl);
    m_split.release(*m_gl);
    m_splitFaces = {};
    if (m_vao)
        m_gl->glDeleteVertexArrays(1, &m_vao);
    if (m_lodFbo)
        m_gl->glDeleteFramebuffers(1, &m_lodFbo);
    if (m_lodColor)
        m_gl->glDeleteTextures(1, &m_lodColor);
    m_vao = m_lodFbo = m_lodColor = 0;
    m_lodSize = QSize();
    if (m_context)
        disconnect(m_context, nullptr, this, nullptr);
    m_gl = nullptr;
    m_context = nullptr;
    m_volumeDirty = true;
}

void VolumeRenderer::setVolume(ConstVolumePtr volume)
{
    m_volume = std::move(volume);
    m_volumeDirty = true;
}

void VolumeRenderer::setTransferFunction(const TransferFunction &tf)
{
    m_tf = tf; // the copy keeps the revision; TfTexture re-bakes only when it differs
}

void VolumeRenderer::setDisplacementField(const DisplacementField *field)
{
    m_field = field;
}

void VolumeRenderer::displacementChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax)
{
    m_fieldTexture.markDirty(nodeMin, nodeMax);
}

void VolumeRenderer::setTextureBudget(std::int64_t bytes)
{
    m_budget = bytes;
    m_volumeDirty = true;
}

void VolumeRenderer::setNeighbourBudget(std::int64_t bytes)
{
    m_neighbourBudget = bytes;
    if (m_gl && bytes < (m_neighbours.valid() ? NeighbourTextures::bytesNeeded(*m_neighbours.source()) : 0))
        m_neighbours.release(*m_gl);
}

bool VolumeRenderer::syncVolume()
{
    if (!m_volumeDirty && m_volume == m_volumeTexture.source()
        && (!m_volume || m_volume->revision() == m_volumeTexture.sourceRevision()))
        return true;
    const QString before = m_volumeTexture.notice();
    QString error;
    const bool ok = m_volumeTexture.upload(*m_gl, m_volume, m_budget, &error);
    m_occupancy.setVolume(m_volumeTexture.sampled());
    m_neighbours.release(*m_gl);
    m_resampled.forget();
    m_volumeDirty = false;
    if (!ok) {
        m_error = error;
        qCWarning(lcRenderer).noquote() << error;
    }
    if (m_volumeTexture.notice() != before)
        Q_EMIT noticeChanged(notice());
    return ok;
}

QString VolumeRenderer::notice() const
{
    QStringList parts;
    for (const QString &p : { m_volumeTexture.notice(), m_gpuNotice })
        if (!p.isEmpty())
            parts << p;
    return parts.join(QLatin1Char(' '));
}

void VolumeRenderer::setGpuNotice(const QString &notice)
{
    if (notice == m_gpuNotice)
        return;
    m_gpuNotice = notice;
    if (!notice.isEmpty())
        qCWarning(lcRenderer).noquote() << notice;
    Q_EMIT noticeChanged(this->notice());
}

GLuint VolumeRenderer::lodFramebuffer(const QSize &size)
{
    if (m_lodFbo && m_lodSize == size)
        return m_lodFbo;
    if (!m_lodFbo) {
        m_gl->glGenFramebuffers(1, &m_lodFbo);
        m_gl->glGenTextures(1, &m_lodColor);
    }
    m_gl->glBindTexture(GL_TEXTURE_2D, m_lodColor);
    m_gl->glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, size.width(), size.height(), 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
    m_gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    m_gl->glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    m_gl->glBindTexture(GL_TEXTURE_2D, 0);
    m_gl->glBindFramebuffer(GL_FRAMEBUFFER, m_lodFbo);
    m_gl->glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, m_lodColor, 0);
    m_lodSize = size;
    return m_lodFbo;
}

RayFrame VolumeRenderer::setUniforms(QOpenGLShaderProgram &p, const Camera &camera, const RenderSettings &s,
    const QSize &size, bool deform, bool skipping)
{
    const ConstVolumePtr &sv = m_volumeTexture.sampled();
    const VolumeGeometry &g = sv->geometry();
    glm::dvec3 growLo(0.0), growHi(0.0);
    if (deform)
        rayGrowthMm(m_fieldTexture.outwardLo(), m_fieldTexture.outwardHi(), double(m_fieldTexture.maxMagnitude()),
            std::clamp(s.inverseIterations, 1, 16), m_volume->geometry().minSpacing(), growLo, growHi);
    const RayFrame f = makeRayFrame(
        g, m_volume->geometry().minSpacing(), camera, double(size.width()) / double(size.height()), s, growLo, growHi);
    p.setUniformValue("u_viewport", QVector2D(float(size.width()), float(size.height())));
    p.setUniformValue("u_eye", qv(f.eye));
    p.setUniformValue("u_forward", qv(f.forward));
    p.setUniformValue("u_right", qv(f.right));
    p.setUniformValue("u_up", qv(f.up));
    p.setUniformValue("u_rightLen2", f.rightLen2);
    p.setUniformValue("u_upLen2", f.upLen2);
    p.setUniformValue("u_ortho", f.orthographic);
    p.setUniformValue("u_boundsMin", qv(f.boundsMin));
    p.setUniformValue("u_boundsMax", qv(f.boundsMax));
    p.setUniformValue("u_clipPlane", QVector4D(f.clipPlane.x, f.clipPlane.y, f.clipPlane.z, f.clipPlane.w));
    p.setUniformValue("u_step", f.step);

    // texel -> data (texture format) -> TF texture coordinate (u + 0.5) / N with u = (v - lo) / (hi - lo) * (N - 1).
    const TfTable &t = m_tfTexture.table();
    double valueScale = 1.0, valueOffset = 0.0;
    tfCoordinateMapping(t, m_volumeTexture, valueScale, valueOffset);
    p.setUniformValue("u_valueScale", float(valueScale));
    p.setUniformValue("u_valueOffset", float(valueOffset));
    p.setUniformValue("u_iso", float((t.coordinate(s.isoValue) + 0.5) / double(t.size())));

    p.setUniformValue("u_gradDelta", qv(f.gradDelta));
    p.setUniformValue("u_gradScale", qv(f.gradScale));
    p.setUniformValue("u_lightDir", qv(f.lightDir));
    p.setUniformValue(
        "u_material", QVector4D(s.material.ambient, s.material.diffuse, s.material.specular, s.material.specularPower));
    p.setUniformValue("u_background", QVector3D(s.background.r, s.background.g, s.background.b));

    p.setUniformValue("u_volume", int(VolumeUnit));
    p.setUniformValue("u_tf", int(TfUnit));
    p.setUniformValue("u_neighPlus", int(PlusUnit));
    p.setUniformValue("u_neighMinus", int(MinusUnit));
    if (skipping) {
        p.setUniformValue("u_occupancy", int(OccupancyUnit));
        p.setUniformValue("u_brickScale", qv(m_occupancy.brickScale()));
        p.setUniformValue("u_occScale", qv(m_occupancy.occScale()));
        const glm::ivec3 e = m_occupancy.extremeVoxel(s.blendMode == BlendMode::Maximum);
        m_gl->glUniform3i(p.uniformLocation("u_extremeVoxel"), e.x, e.y, e.z);
    }
    if (deform && m_field) {
        const glm::dvec3 nodes(m_field->nodes());
        p.setUniformValue("u_field", int(FieldUnit));
        p.setUniformValue("u_fieldScale", qv(glm::vec3((nodes - 1.0) / nodes)));
        p.setUniformValue("u_fieldOffset", qv(glm::vec3(0.5 / nodes)));
        p.setUniformValue("u_fieldToTex", qv(glm::vec3(1.0 / g.boxSizeMm())));
        p.setUniformValue("u_corrB", int(CorrBUnit));
        p.setUniformValue("u_corrC", int(CorrCUnit));
        p.setUniformValue("u_start", int(StartUnit));
        p.setUniformValue("u_cellDistance", int(CellDistanceUnit));
        const DeformedCells &cells = m_fieldTexture.cells();
        const CellMarks &marks = cells.marks(s.shading);
        p.setUniformValue("u_marchScale", qv(glm::vec3(cells.count) / glm::vec3(cells.marchFactor)));
        p.setUniformValue("u_marchTexScale", qv(1.0f / glm::vec3(cells.marchCount)));
        p.setUniformValue("u_deformMin", qv(marks.boxMin));
        p.setUniformValue("u_deformMax", qv(marks.boxMax));
    }
    return f;
}

bool VolumeRenderer::drawSplit(QOpenGLShaderProgram &deformed, const RaycastFeatures &features, const RayFrame &frame,
    const Camera &camera, const RenderSettings &settings, const QSize &size, bool skipping, GLuint target)
{
    GlFunctions &gl = *m_gl;
    RaycastFeatures outsideFeatures = features;
    outsideFeatures.deformOutside = true;
    QString error;
    QOpenGLShaderProgram *outside = m_programs.program(outsideFeatures, &error);
    if (!outside)
        return false;
    const CellMarks &marks = m_fieldTexture.cells().marks(settings.shading);
    const SplitFacesKey key { m_fieldTexture.version(), settings.shading, frame.boundsMin, frame.boundsMax };
    if (key != m_splitFaces) {
        // A hundredth of a voxel of margin (texture units), far less than a block. u is zero on the region's surface
        // (its faces border unmarked cells only), so a ray that grazes it within the rasterizer's rounding, should a
        // voxel project to less than a tenth of a pixel, still loses nothing it could show.
        const float grow = 0.01f / float(std::max({ m_volume->dims().x, m_volume->dims().y, m_volume->dims().z }));
        m_split.setFaces(
            gl, deformedRegionFaces(m_fieldTexture.cells(), marks, frame.boundsMin, frame.boundsMax, grow));
        m_splitFaces = key;
    }
    if (!m_split.begin(gl, size, frame, &error)) {
        qCDebug(lcRenderer) << "deformed frame in one pass:" << error;
        gl.glBindFramebuffer(GL_FRAMEBUFFER, target);
        gl.glViewport(0, 0, size.width(), size.height());
        return false;
    }
    gl.glBindVertexArray(m_vao);
    m_split.selectDeformed(gl);
    deformed.bind();
    gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    outside->bind();
    setUniforms(*outside, camera, settings, size, true, skipping);
    m_split.selectUndeformed(gl);
    gl.glDrawArrays(GL_TRIANGLES, 0, 3);
    outside->release();
    gl.glBindVertexArray(0);
    m_split.end(gl, target);
    return true;
}

bool VolumeRenderer::render(const Camera &camera, const RenderSettings &settings, const QSize &viewport, GLuint fbo)
{
    if (!m_gl || viewport.isEmpty())
        return false;
    GlFunctions &gl = *m_gl;
    const glm::vec3 bg = settings.background;
    auto clearTarget = [&] {
        gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
        gl.glViewport(0, 0, viewport.width(), viewport.height());
        gl.glClearColor(bg.r, bg.g, bg.b, 1.0f);
        gl.glClear(GL_COLOR_BUFFER_BIT);
    };
    if (!m_volume || !syncVolume() || !m_volumeTexture.id()) {
        clearTarget();
        return m_volume == nullptr;
    }

    m_timer.begin(gl);
    const bool composite = settings.blendMode == BlendMode::Composite;
    const RayFrame probe = makeRayFrame(
        m_volumeTexture.sampled()->geometry(), m_volume->geometry().minSpacing(), camera, 1.0, settings, 0.0);
    const bool rebaked = m_tfTexture.update(gl, m_tf, m_volume->minValue(), m_volume->maxValue(),
        composite ? double(probe.opacityExponent) : 1.0, m_tableSize);
    Q_UNUSED(rebaked);
    const bool deformed = m_fieldTexture.sync(gl, m_field);
    // A deformation that holds still, drawn from its resampling as an undeformed volume
    // (render/resampleddeformation.h).
    const bool resamplable = settings.resampleSettledDeformation && settings.blendMode != BlendMode::Maximum
        && settings.blendMode != BlendMode::Minimum
        && glm::all(glm::lessThan(glm::max(m_fieldTexture.outwardLo(), m_fieldTexture.outwardHi()), glm::dvec3(1e-6)));
    m_lastFrameResampled = deformed && resamplable
        && m_resampled.apply(gl, *m_field, m_fieldTexture.version(), m_fieldTexture.cells().marks(false),
            std::clamp(settings.inverseIterations, 1, 16));
    if (!m_lastFrameResampled)
        m_resampled.restore(gl);
    const bool deform = deformed && !m_lastFrameResampled;
    const bool modeSkipping = settings.emptySpaceSkipping && modeSkips(settings.blendMode, deform);
    bool skipping = modeSkipping;
    if (skipping) {
        double valueScale = 1.0, valueOffset = 0.0;
        tfCoordinateMapping(m_tfTexture.table(), m_volumeTexture, valueScale, valueOffset);
        // The GPU's samples and the bounds' own rounding stay within 2^-21 of this (a few single-precision roundings
        // of the texel, its filter, the scale and the offset); four times that keeps every bound on the safe side.
        const double margin = std::ldexp(std::abs(valueScale) + std::abs(valueOffset) + 1.0, -19);
        skipping = m_occupancy.update(gl, m_tfTexture.table(), m_tfTexture.classificationKey(), settings.blendMode,
            margin, deform ? m_field : nullptr, m_fieldTexture.version(), std::clamp(settings.inverseIterations, 1, 16),
            settings.isoValue);
        // The average skips only constant bricks, one at a time, and its per-sample lookup costs about as much as a
        // sample on llvmpipe (README.md, "Measured"): worth it only where most bricks are constant (air without noise).
        if (settings.blendMode == BlendMode::Average && m_occupancy.emptyFraction() < 0.5)
            skipping = false;
    }
    QStringList gpu;
    if (m_field && !m_fieldTexture.allocationError().isEmpty())
        gpu << QStringLiteral("Deformation not shown: %1.").arg(m_fieldTexture.allocationError());
    if (modeSkipping && !skipping && !m_occupancy.allocationError().isEmpty())
        gpu << QStringLiteral("Empty-space skipping off: its texture could not be allocated (%1).")
                   .arg(m_occupancy.allocationError());
    setGpuNotice(gpu.join(QLatin1Char(' ')));

    RaycastFeatures features;
    features.blend = settings.blendMode;
    features.shading = settings.shading;
    features.deform = deform;
    features.inverseIterations = std::clamp(settings.inverseIterations, 1, 16);
    // Under deformation too: the gradient is taken at the rest position and corrected by C = J^-T - I.
    const bool shaded = settings.shading
        && (settings.blendMode == BlendMode::Composite || settings.blendMode == BlendMode::Isosurface);
    if (shaded && !m_neighbours.valid() && m_neighbourBudget > 0
        && m_neighbours.upload(gl, *m_volumeTexture.sampled(), m_neighbourBudget))
        m_resampled.neighboursUploaded(gl);
    features.neighbours = shaded && m_neighbours.valid();
    features.skipping = skipping;
    features.jitter = settings.jitter;
    features.clipPlane = settings.clip.enabled;
    QOpenGLShaderProgram *prog = m_programs.program(features, &m_error);
    if (!prog) {
        m_timer.end(gl);
        clearTarget();
        return false;
    }

    const double scale = std::clamp(settings.lodResolutionScale, 0.1, 1.0);
    const QSize size = scale < 1.0 ? QSize(std::max(1, int(std::lround(viewport.width() * scale))),
                           std::max(1, int(std::lround(viewport.height() * scale))))
                                   : viewport;
    const GLuint target = size == viewport ? fbo : lodFramebuffer(size);
    gl.glBindFramebuffer(GL_FRAMEBUFFER, target);
    gl.glViewport(0, 0, size.width(), size.height());
    gl.glDisable(GL_DEPTH_TEST);
    gl.glDisable(GL_BLEND);
    gl.glDisable(GL_CULL_FACE);

    prog->bind();
    const RayFrame frame = setUniforms(*prog, camera, settings, size, deform, skipping);
    gl.glActiveTexture(GL_TEXTURE0 + VolumeUnit);
    gl.glBindTexture(GL_TEXTURE_3D, m_volumeTexture.id());
    gl.glActiveTexture(GL_TEXTURE0 + TfUnit);
    gl.glBindTexture(GL_TEXTURE_1D, m_tfTexture.id());
    gl.glActiveTexture(GL_TEXTURE0 + OccupancyUnit);
    gl.glBindTexture(GL_TEXTURE_3D, skipping ? m_occupancy.id() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + FieldUnit);
    gl.glBindTexture(GL_TEXTURE_3D, deform ? m_fieldTexture.id() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + PlusUnit);
    gl.glBindTexture(GL_TEXTURE_3D, features.neighbours ? m_neighbours.plus() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + MinusUnit);
    gl.glBindTexture(GL_TEXTURE_3D, features.neighbours ? m_neighbours.minus() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + CorrBUnit);
    gl.glBindTexture(GL_TEXTURE_3D, deform ? m_fieldTexture.correctionB() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + CorrCUnit);
    gl.glBindTexture(GL_TEXTURE_3D, deform ? m_fieldTexture.correctionC() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + StartUnit);
    gl.glBindTexture(GL_TEXTURE_3D, deform ? m_fieldTexture.inverseStart() : 0);
    gl.glActiveTexture(GL_TEXTURE0 + CellDistanceUnit);
    gl.glBindTexture(GL_TEXTURE_3D, deform ? m_fieldTexture.cellDistance(settings.shading) : 0);
    m_lastFrameSplit = deform && m_deformSplit && m_fieldTexture.cells().marks(settings.shading).marked > 0
        && drawSplit(*prog, features, frame, camera, settings, size, skipping, target);
    if (!m_lastFrameSplit) {
        prog->bind();
        gl.glBindVertexArray(m_vao);
        gl.glDrawArrays(GL_TRIANGLES, 0, 3);
        gl.glBindVertexArray(0);
    }
    prog->release();
    gl.glActiveTexture(GL_TEXTURE0);

    if (target != fbo) {
        // Reduced resolution while interacting: stretch to the full viewport with linear filtering.
        gl.glBindFramebuffer(GL_READ_FRAMEBUFFER, target);
        gl.glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo);
        gl.glBlitFramebuffer(0, 0, size.width(), size.height(), 0, 0, viewport.width(), viewport.height(),
            GL_COLOR_BUFFER_BIT, GL_LINEAR);
        gl.glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    }
    m_timer.end(gl);
    return true;
}

} // namespace palpate
