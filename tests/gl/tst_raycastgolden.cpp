// SPDX-License-Identifier: MIT
// GL ray caster against the CPU reference (core/raycast/cpuraycaster.cpp) on small synthetic volumes.
#include "common/renderfixtures.h"
#include "core/raycast/cpuraycaster.h"
#include "render/offscreenrenderer.h"

#include <QtTest>

#include <glm/gtc/matrix_transform.hpp>

#include <cmath>

using namespace palpate;
using namespace palpate::test;

namespace {

// 35 dB (RMS error below 4.5 grey levels of 255): the GPU and the CPU take the same samples, but llvmpipe
// filters 8-bit textures with 8-bit interpolation weights and evaluates pow/inversesqrt in its own
// single-precision approximations, so a few pixels along sharp silhouettes differ by more than one level.
constexpr double goldenPsnr = 35.0;
// 45 dB: skipping only drops samples whose opacity is exactly zero, so any difference would be a bug; the
// margin only absorbs a one-level rounding difference should the compiler reorder the loop.
constexpr double skippingPsnr = 45.0;
constexpr int imageSize = 64;

struct Scene
{
    VolumePtr volume;
    TransferFunction tf;
    Camera camera;
};

Scene makeScene(
    VoxelType type, const glm::dvec3 &spacing, const glm::dmat3 &direction, double lo, double hi, bool ortho)
{
    Scene s;
    s.volume = makeShellVolume(glm::ivec3(28, 30, 26), type, spacing, direction, lo, hi);
    s.tf = makeTestTf(lo, hi);
    s.camera = makeObliqueCamera(*s.volume, ortho);
    return s;
}

// For the projections' skipping: air of one value (constant bricks for the average, bricks the MIP's table shows as
// empty), a soft ball with a ramp inside it, a saturated bright plateau at the front (the MIP may stop there) and a
// dark plateau at the back (the MinIP's global minimum), so a ray's maximum or minimum is reached early and the
// bricks after it cannot beat it.
VolumePtr makeProjectionVolume()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(44, 40, 36);
    g.spacing = glm::dvec3(1.0, 0.9, 1.2);
    VolumePtr v = Volume::create(g, VoxelType::UInt8);
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(g.dims) * 2.0 - 1.0;
                const double r = glm::length(p);
                double s = 30.0;
                if (r < 0.8)
                    s = 90.0 + 80.0 * (p.x + 1.0) * (1.0 - r) + 15.0 * std::sin(9.0 * p.y) * std::cos(7.0 * p.z);
                if (glm::length(p - glm::dvec3(-0.25, -0.3, 0.2)) < 0.22)
                    s = 255.0;
                if (glm::length(p - glm::dvec3(0.3, 0.35, -0.2)) < 0.2)
                    s = 0.0;
                v->setValue(i, j, k, s);
            }
    v->markModified();
    return v;
}

glm::dmat3 rotation(double degrees, const glm::dvec3 &axis)
{
    return glm::dmat3(glm::rotate(glm::dmat4(1.0), glm::radians(degrees), glm::normalize(axis)));
}

} // namespace

class TestRaycastGolden : public QObject
{
    Q_OBJECT

private:
    OffscreenRenderer m_gl;

    QImage renderGl(const Scene &s, const RenderSettings &settings)
    {
        m_gl.renderer().setVolume(s.volume);
        m_gl.renderer().setTransferFunction(s.tf);
        m_gl.renderer().setDisplacementField(nullptr);
        QString error;
        if (!m_gl.draw(s.camera, settings, &error))
            qWarning() << "GL draw failed:" << error;
        return m_gl.image();
    }

    // Skipping on and off: the same image to the last bit.
    void requireSameImage(const QString &name, const QImage &a, const QImage &b)
    {
        const int d = maxChannelDifference(a, b);
        if (d != 0)
            QFAIL(qPrintable(QStringLiteral("skipping changes the image by up to %1 levels; images in %2")
                                 .arg(d)
                                 .arg(writeDiffImages(name, a, b))));
    }

    void compareToCpu(const QString &name, const Scene &s, const RenderSettings &settings, double minPsnr)
    {
        const QImage gl = renderGl(s, settings);
        const QImage cpu = toQImage(CpuRayCaster(s.volume, s.tf, settings).render(s.camera, imageSize, imageSize));
        QVERIFY2(nonBlank(cpu), "the reference image is blank: the scene shows nothing");
        const double p = psnr(gl, cpu);
        if (p < minPsnr) {
            const QString dir = writeDiffImages(name, gl, cpu);
            QFAIL(qPrintable(
                QStringLiteral("%1: PSNR %2 dB < %3 dB; images in %4").arg(name).arg(p).arg(minPsnr).arg(dir)));
        }
        qInfo().noquote() << name << "PSNR" << p << "dB";
    }

private Q_SLOTS:
    void initTestCase()
    {
        QString error;
        if (!m_gl.create(QSize(imageSize, imageSize), &error))
            QSKIP(qPrintable(QStringLiteral("no OpenGL 3.3 core context: %1").arg(error)));
    }

    void goldenAgainstCpu_data()
    {
        QTest::addColumn<int>("voxelType");
        QTest::addColumn<int>("blend");
        QTest::addColumn<bool>("shading");
        QTest::addColumn<bool>("ortho");
        QTest::addColumn<QString>("variant");

        const int u8 = int(VoxelType::UInt8);
        QTest::newRow("composite") << u8 << int(BlendMode::Composite) << false << false << "";
        QTest::newRow("composite-shaded") << u8 << int(BlendMode::Composite) << true << false << "";
        QTest::newRow("composite-noskip") << u8 << int(BlendMode::Composite) << true << false << "noskip";
        QTest::newRow("mip") << u8 << int(BlendMode::Maximum) << false << false << "";
        QTest::newRow("minip") << u8 << int(BlendMode::Minimum) << false << false << "crop";
        QTest::newRow("average") << u8 << int(BlendMode::Average) << false << false << "";
        QTest::newRow("iso") << u8 << int(BlendMode::Isosurface) << false << false << "";
        QTest::newRow("iso-shaded") << u8 << int(BlendMode::Isosurface) << true << false << "";
        QTest::newRow("orthographic-shaded") << u8 << int(BlendMode::Composite) << true << true << "";
        QTest::newRow("crop-box") << u8 << int(BlendMode::Composite) << true << false << "crop";
        QTest::newRow("clip-plane") << u8 << int(BlendMode::Composite) << true << false << "clip";
        QTest::newRow("anisotropic") << u8 << int(BlendMode::Composite) << true << false << "aniso";
        QTest::newRow("rotated-direction") << u8 << int(BlendMode::Composite) << true << false << "rotated";
        QTest::newRow("jitter") << u8 << int(BlendMode::Composite) << false << false << "jitter";
        QTest::newRow("int8") << int(VoxelType::Int8) << int(BlendMode::Composite) << true << false << "";
        QTest::newRow("uint16") << int(VoxelType::UInt16) << int(BlendMode::Composite) << true << false << "";
        QTest::newRow("int16-ct") << int(VoxelType::Int16) << int(BlendMode::Composite) << true << false << "";
        QTest::newRow("int32") << int(VoxelType::Int32) << int(BlendMode::Maximum) << false << false << "";
        QTest::newRow("float32") << int(VoxelType::Float32) << int(BlendMode::Composite) << true << false << "";
    }

    void goldenAgainstCpu()
    {
        QFETCH(int, voxelType);
        QFETCH(int, blend);
        QFETCH(bool, shading);
        QFETCH(bool, ortho);
        QFETCH(QString, variant);
        const auto type = VoxelType(voxelType);
        double lo = 0.0, hi = 255.0;
        if (type == VoxelType::Int8)
            lo = -120.0, hi = 120.0;
        else if (type == VoxelType::UInt16)
            hi = 4000.0;
        else if (type == VoxelType::Int16)
            lo = -1000.0, hi = 2000.0; // CT-like, in HU
        else if (type == VoxelType::Int32)
            lo = -70000.0, hi = 90000.0;
        else if (type == VoxelType::Float32)
            lo = -0.5, hi = 1.5;
        glm::dvec3 spacing(1.0);
        glm::dmat3 direction(1.0);
        if (variant == QLatin1String("aniso"))
            spacing = glm::dvec3(0.7, 1.0, 2.2);
        if (variant == QLatin1String("rotated"))
            direction = rotation(33.0, glm::dvec3(1.0, 2.0, 0.5));
        const Scene s = makeScene(type, spacing, direction, lo, hi, ortho);

        RenderSettings rs;
        rs.blendMode = BlendMode(blend);
        rs.shading = shading;
        rs.isoValue = lo + 0.55 * (hi - lo);
        rs.emptySpaceSkipping = variant != QLatin1String("noskip");
        rs.jitter = variant == QLatin1String("jitter");
        if (variant == QLatin1String("crop")) {
            rs.crop.enabled = true;
            rs.crop.min = glm::dvec3(0.1, 0.0, 0.2);
            rs.crop.max = glm::dvec3(0.8, 0.55, 1.0);
        }
        if (variant == QLatin1String("clip")) {
            const VolumeGeometry &g = s.volume->geometry();
            rs.clip.enabled = true;
            rs.clip.point = g.indexToPhysical(glm::dvec3(g.dims) * 0.5);
            rs.clip.normal = glm::dvec3(-1.0, 0.4, -0.3);
        }
        compareToCpu(QString::fromLatin1(QTest::currentDataTag()), s, rs, goldenPsnr);
    }

    void skippingMatchesNoSkipping()
    {
        const Scene s = makeScene(VoxelType::UInt8, glm::dvec3(1.0), glm::dmat3(1.0), 0.0, 255.0, false);
        for (bool shade : { false, true }) {
            RenderSettings on;
            on.shading = shade;
            RenderSettings off = on;
            off.emptySpaceSkipping = false;
            const QImage a = renderGl(s, on);
            QVERIFY2(m_gl.renderer().emptyBrickFraction() > 0.05, "the test scene has no empty bricks to skip");
            const QImage b = renderGl(s, off);
            const double p = psnr(a, b);
            if (p < skippingPsnr)
                QFAIL(qPrintable(QStringLiteral("skipping changes the image: %1 dB; images in %2")
                                     .arg(p)
                                     .arg(writeDiffImages(QStringLiteral("skip"), a, b))));
            qInfo() << "skipping on/off PSNR" << p << "(shading" << shade << ")";
        }
    }

    void projectionSkippingMatchesNoSkipping_data()
    {
        QTest::addColumn<int>("blend");
        QTest::addColumn<QString>("variant");
        QTest::addColumn<double>("minSkipped"); // the share of bricks the occupancy leaves out, at least
        // MIP: the air is below the table's first opaque entry. MinIP: with a table clear from 100 up, the
        // bright plateau and most of the ball. Average: the air's constant bricks (the renderer skips the average
        // only where at least half the bricks are constant).
        QTest::newRow("mip") << int(BlendMode::Maximum) << "" << 0.2;
        QTest::newRow("mip-ortho") << int(BlendMode::Maximum) << "ortho" << 0.2;
        QTest::newRow("mip-crop") << int(BlendMode::Maximum) << "crop" << 0.2;
        QTest::newRow("minip") << int(BlendMode::Minimum) << "clear-top" << 0.02;
        QTest::newRow("minip-ortho") << int(BlendMode::Minimum) << "clear-top-ortho" << 0.02;
        QTest::newRow("average") << int(BlendMode::Average) << "" << 0.5;
        QTest::newRow("average-crop") << int(BlendMode::Average) << "crop" << 0.5;
    }

    // Skipping in the projections leaves out only samples that cannot change the pixel (blend_projection.glsl):
    // the same image to the last bit, and the reference's within the golden tolerance.
    void projectionSkippingMatchesNoSkipping()
    {
        QFETCH(int, blend);
        QFETCH(QString, variant);
        QFETCH(double, minSkipped);
        Scene s;
        s.volume = makeProjectionVolume();
        s.tf.setPoints({
            { 0.0, glm::vec3(0.1f, 0.1f, 0.4f), 0.0 },
            { 40.0, glm::vec3(0.3f, 0.2f, 0.1f), 0.0 },
            { 150.0, glm::vec3(0.9f, 0.6f, 0.3f), 0.5 },
            { 255.0, glm::vec3(1.0f), 0.9 },
        });
        if (variant.startsWith(QLatin1String("clear-top")))
            s.tf.setPoints({
                { 0.0, glm::vec3(0.2f, 0.3f, 1.0f), 0.9 },
                { 60.0, glm::vec3(0.9f, 0.6f, 0.3f), 0.5 },
                { 100.0, glm::vec3(1.0f), 0.0 },
                { 255.0, glm::vec3(1.0f), 0.0 },
            });
        s.camera = makeObliqueCamera(*s.volume, variant.endsWith(QLatin1String("ortho")));
        RenderSettings on;
        on.blendMode = BlendMode(blend);
        if (variant == QLatin1String("crop")) {
            on.crop.enabled = true;
            on.crop.min = glm::dvec3(0.05, 0.1, 0.0);
            on.crop.max = glm::dvec3(0.9, 0.85, 0.8);
        }
        RenderSettings off = on;
        off.emptySpaceSkipping = false;
        const QImage a = renderGl(s, on);
        const double skipped = m_gl.renderer().emptyBrickFraction();
        QVERIFY2(skipped >= minSkipped, qPrintable(QStringLiteral("skips only %1 of the bricks").arg(skipped)));
        const QImage b = renderGl(s, off);
        QVERIFY(nonBlank(a));
        requireSameImage(QStringLiteral("projskip"), a, b);
        if (QTest::currentTestFailed())
            return;
        const QImage cpu = toQImage(CpuRayCaster(s.volume, s.tf, on).render(s.camera, imageSize, imageSize));
        const double p = psnr(a, cpu);
        if (p < goldenPsnr)
            QFAIL(qPrintable(QStringLiteral("against the reference: %1 dB; images in %2")
                                 .arg(p)
                                 .arg(writeDiffImages(QStringLiteral("projcpu"), a, cpu))));
        qInfo().noquote() << QTest::currentDataTag() << "bricks skipped" << skipped << "PSNR to CPU" << p;
    }

    void isosurfaceSkippingMatchesNoSkipping_data()
    {
        QTest::addColumn<double>("iso");
        QTest::addColumn<QString>("variant");
        // 150: inside the ball's ramp (the air, 30, and most of the ball's outer part lie below it); 20: below the
        // air, so every ray starts at or above the threshold and may skip only after a crossing down (the dark
        // hole, 0); 260: above every value, nothing to hit.
        // Shaded, so that a hit refined between other samples shows; coarse: 1.5-voxel steps, where the first
        // sample past a skipped brick can read beyond its range, so the landing matters.
        QTest::newRow("iso-150") << 150.0 << "";
        QTest::newRow("iso-150-shaded") << 150.0 << "shaded";
        QTest::newRow("iso-150-shaded-coarse") << 150.0 << "shaded-coarse";
        QTest::newRow("iso-120-shaded-coarse") << 120.0 << "shaded-coarse";
        QTest::newRow("iso-150-shaded-ortho") << 150.0 << "shaded-ortho";
        QTest::newRow("iso-150-shaded-crop") << 150.0 << "shaded-crop";
        QTest::newRow("iso-150-shaded-jitter") << 150.0 << "shaded-jitter";
        QTest::newRow("iso-20-starts-above-shaded") << 20.0 << "shaded";
        QTest::newRow("iso-20-starts-above-shaded-coarse") << 20.0 << "shaded-coarse";
        QTest::newRow("iso-260-nothing") << 260.0 << "";
        // A dark ball (0) in a bright field (30): every ray starts above the threshold and its hit is the crossing
        // down into the ball, whose inner bricks lie below it: skipping there would move the hit.
        QTest::newRow("iso-20-hole-shaded") << 20.0 << "hole-shaded";
        QTest::newRow("iso-20-hole-shaded-coarse") << 20.0 << "hole-shaded-coarse";
        QTest::newRow("iso-20-hole-shaded-3-voxel-steps") << 20.0 << "hole-shaded-steps3";
    }

    // Skipping in the isosurface leaves out only samples below the threshold, and lands on the last of them, so the
    // crossing test compares the same pairs of samples (blend_iso.glsl): the same image to the last bit.
    void isosurfaceSkippingMatchesNoSkipping()
    {
        QFETCH(double, iso);
        QFETCH(QString, variant);
        Scene s;
        s.volume = makeProjectionVolume();
        if (variant.startsWith(QLatin1String("hole"))) {
            VolumeGeometry g;
            g.dims = glm::ivec3(40);
            s.volume = Volume::create(g, VoxelType::UInt8);
            for (int k = 0; k < 40; ++k)
                for (int j = 0; j < 40; ++j)
                    for (int i = 0; i < 40; ++i)
                        s.volume->setValue(i, j, k, glm::length(glm::dvec3(i, j, k) - 19.5) < 13.0 ? 0.0 : 30.0);
            s.volume->markModified();
        }
        s.tf.setPoints({
            { 0.0, glm::vec3(0.1f, 0.1f, 0.4f), 0.0 },
            { 150.0, glm::vec3(0.9f, 0.6f, 0.3f), 0.5 },
            { 255.0, glm::vec3(1.0f), 0.9 },
        });
        s.camera = makeObliqueCamera(*s.volume, variant.endsWith(QLatin1String("ortho")));
        RenderSettings on;
        on.blendMode = BlendMode::Isosurface;
        on.isoValue = iso;
        on.shading = variant.contains(QLatin1String("shaded"));
        on.jitter = variant.endsWith(QLatin1String("jitter"));
        if (variant.endsWith(QLatin1String("coarse")))
            on.sampleDistance = 1.5;
        if (variant.endsWith(QLatin1String("steps3")))
            on.sampleDistance = 3.0;
        if (variant.endsWith(QLatin1String("crop"))) {
            on.crop.enabled = true;
            on.crop.min = glm::dvec3(0.05, 0.1, 0.0);
            on.crop.max = glm::dvec3(0.9, 0.85, 0.8);
        }
        RenderSettings off = on;
        off.emptySpaceSkipping = false;
        const QImage a = renderGl(s, on);
        const double skipped = m_gl.renderer().emptyBrickFraction();
        const QImage b = renderGl(s, off);
        requireSameImage(QStringLiteral("isoskip"), a, b);
        if (QTest::currentTestFailed())
            return;
        if (iso < 255.0)
            QVERIFY(nonBlank(a));
        // Unshaded, the flat surface's silhouette pixels dominate a PSNR (goldenAgainstCpu has the unshaded iso).
        if (on.shading && on.sampleDistance < 1.0) {
            const QImage cpu = toQImage(CpuRayCaster(s.volume, s.tf, on).render(s.camera, imageSize, imageSize));
            const double p = psnr(a, cpu);
            if (p < goldenPsnr)
                QFAIL(qPrintable(QStringLiteral("against the reference: %1 dB; images in %2")
                                     .arg(p)
                                     .arg(writeDiffImages(QStringLiteral("isocpu"), a, cpu))));
        }
        if (iso > 100.0)
            QVERIFY2(skipped > 0.3, qPrintable(QStringLiteral("skips only %1 of the bricks").arg(skipped)));
        qInfo().noquote() << QTest::currentDataTag() << "bricks skipped" << skipped;
    }

    void neighbourShadingMatchesSevenFetches()
    {
        // Two-fetch central differences (render/neighbourtextures.h) must give the seven-fetch image.
        const Scene s = makeScene(VoxelType::Int16, glm::dvec3(0.8, 1.0, 1.6), glm::dmat3(1.0), -1000.0, 2000.0, false);
        RenderSettings rs;
        rs.shading = true;
        const QImage two = renderGl(s, rs);
        QVERIFY(m_gl.renderer().usingNeighbourTextures());
        m_gl.renderer().setNeighbourBudget(0);
        const QImage seven = renderGl(s, rs);
        QVERIFY(!m_gl.renderer().usingNeighbourTextures());
        m_gl.renderer().setNeighbourBudget(VolumeRenderer::defaultNeighbourBudget);
        const double p = psnr(two, seven);
        if (p < skippingPsnr)
            QFAIL(qPrintable(QStringLiteral("neighbour shading differs: %1 dB; images in %2")
                                 .arg(p)
                                 .arg(writeDiffImages(QStringLiteral("neighbours"), two, seven))));
        qInfo() << "neighbour vs seven-fetch shading PSNR" << p;
    }

    void reducedResolutionIsStretchedToTheViewport()
    {
        // LOD while interacting: half the pixels, blitted up. Blurrier, never blank or misplaced.
        const Scene s = makeScene(VoxelType::UInt8, glm::dvec3(1.0), glm::dmat3(1.0), 0.0, 255.0, false);
        RenderSettings full;
        full.shading = true;
        RenderSettings coarse = full;
        coarse.lodResolutionScale = 0.5;
        coarse.lodSampleScale = 1.5;
        const QImage a = renderGl(s, full);
        const QImage b = renderGl(s, coarse);
        QCOMPARE(b.size(), a.size());
        // 20 dB: a half-resolution image of a 64-pixel view differs along every edge; a shifted or empty
        // image would score far lower (the view is 40% background).
        const double p = psnr(a, b);
        QVERIFY2(p > 20.0 && p < 60.0, qPrintable(QString::number(p)));
    }

    void jitterOffIsDeterministic()
    {
        const Scene s = makeScene(VoxelType::UInt8, glm::dvec3(1.0), glm::dmat3(1.0), 0.0, 255.0, false);
        RenderSettings rs;
        rs.shading = true;
        const QImage a = renderGl(s, rs);
        const QImage b = renderGl(s, rs);
        QCOMPARE(a, b);
    }

    void transferFunctionUploadsOnlyOnChange()
    {
        Scene s = makeScene(VoxelType::UInt8, glm::dvec3(1.0), glm::dmat3(1.0), 0.0, 255.0, false);
        RenderSettings rs;
        renderGl(s, rs);
        const auto bakes = m_gl.renderer().tfBakeCount();
        renderGl(s, rs);
        renderGl(s, rs);
        QCOMPARE(m_gl.renderer().tfBakeCount(), bakes);
        s.tf.setPoint(2, TfPoint { 128.0, glm::vec3(0.2f, 0.9f, 0.2f), 0.3 });
        const QImage changed = renderGl(s, rs);
        QCOMPARE(m_gl.renderer().tfBakeCount(), bakes + 1);
        const QImage cpu = toQImage(CpuRayCaster(s.volume, s.tf, rs).render(s.camera, imageSize, imageSize));
        QVERIFY(psnr(changed, cpu) >= goldenPsnr);
    }

    void oversizedVolumeIsDownsampledNotBlank()
    {
        const Scene s = makeScene(VoxelType::UInt16, glm::dvec3(1.0), glm::dmat3(1.0), 0.0, 4000.0, false);
        VolumeRenderer &r = m_gl.renderer();
        QSignalSpy spy(&r, &VolumeRenderer::noticeChanged);
        r.setTextureBudget(8 * 1024); // far below the 43 KB this volume needs
        RenderSettings rs;
        rs.shading = true;
        const QImage gl = renderGl(s, rs);
        QVERIFY2(r.notice().contains(QLatin1String("downsampled")), qPrintable(r.notice()));
        QCOMPARE(spy.count(), 1);
        QVERIFY(r.sampledVolume()->voxelCount() * 2 <= 8 * 1024);
        QVERIFY(nonBlank(gl));
        // The reference renders the same downsampled grid: the renderer is still exact, just coarser.
        CpuRayCaster ref(r.sampledVolume(), s.tf, rs);
        ref.matchSourceVolume(*s.volume);
        const QImage cpu = toQImage(ref.render(s.camera, imageSize, imageSize));
        const double p = psnr(gl, cpu);
        QVERIFY2(p >= goldenPsnr, qPrintable(QStringLiteral("downsampled PSNR %1").arg(p)));
        r.setTextureBudget(VolumeRenderer::defaultTextureBudget);
        renderGl(s, rs);
        QVERIFY(r.notice().isEmpty());
    }

    void pickFindsTheShell()
    {
        const Scene s = makeScene(VoxelType::UInt8, glm::dvec3(1.0), glm::dmat3(1.0), 0.0, 255.0, false);
        const CpuRayCaster cpu(s.volume, s.tf, RenderSettings {});
        const Ray ray = s.camera.rayThrough(glm::dvec2(0.0), 1.0);
        const auto hit = cpu.pickFirstVisible(ray);
        QVERIFY(hit.has_value());
        // The centre ray meets the shell (radius 0.55..0.85 of the half box) before the centre.
        const glm::dvec3 centre = s.camera.focalPoint;
        const double d = glm::length(*hit - centre);
        QVERIFY2(d > 3.0 && d < 14.0, qPrintable(QString::number(d)));
        Ray away = ray;
        away.direction = -ray.direction;
        QVERIFY(!cpu.pickFirstVisible(away).has_value());
    }
};

QTEST_MAIN(TestRaycastGolden)
#include "tst_raycastgolden.moc"
