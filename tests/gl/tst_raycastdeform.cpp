// SPDX-License-Identifier: MIT
// The deformed GL ray caster (k inverse iterations per sample, grown ray bounds, deformed-space gradients,
// dilated occupancy) against the CPU reference.
#include "common/renderfixtures.h"
#include "core/raycast/cpuraycaster.h"
#include "core/raycast/deformedresample.h"
#include "core/raycast/deformedsampling.h"
#include "render/glallocationcheck.h"
#include "render/offscreenrenderer.h"

#include <QtTest>

#include <cmath>
#include <cstring>

using namespace palpate;
using namespace palpate::test;

namespace {

// 35 dB: as in tst_raycastgolden; the displacement texture is RGBA32F, so the field adds no error of its own
// beyond single-precision trilinear weights.
constexpr double goldenPsnr = 35.0;
constexpr int maxPixelDifference = 20; // of 255, any channel of any pixel (measured: 13 at worst)
// 45 dB: skipping over the dilated occupancy only drops zero-opacity samples.
constexpr double skippingPsnr = 45.0;
constexpr int imageSize = 64;
constexpr int resampledPixelDifference = 32;
constexpr double resampledPixelsOff = 0.02;

// A smooth bulge: tissue near a point on the +x side moves outward (+x) and up, by up to `amount` mm, so
// part of the shell leaves the original box.
// cutoff > 0: nodes farther than cutoff * radius from the centre stay at zero, so the field is local and the
// renderer skips the inverse iterations (and the shading correction) in most cells.
void addBulge(
    DisplacementField &f, const glm::dvec3 &centreFraction, const glm::dvec3 &direction, double amount, double cutoff)
{
    const glm::dvec3 box = f.boxSizeMm();
    const glm::dvec3 centre = centreFraction * box;
    const double radius = 0.35 * box.x;
    for (int c = 0; c < f.nodes().z; ++c)
        for (int b = 0; b < f.nodes().y; ++b)
            for (int a = 0; a < f.nodes().x; ++a) {
                const double r = glm::length(f.nodeRestPosition(a, b, c) - centre) / radius;
                const double w = cutoff > 0.0 && r > cutoff ? 0.0 : std::exp(-2.0 * r * r);
                const glm::vec3 u = f.at(f.nodeIndex(a, b, c)) + glm::vec3(direction * (amount * w));
                f.set(f.nodeIndex(a, b, c), u);
            }
    f.touch();
}

void bulge(DisplacementField &f, double amount, double cutoff = 0.0)
{
    addBulge(f, glm::dvec3(0.85, 0.5, 0.55), glm::dvec3(1.0, 0.0, 0.4), amount, cutoff);
}

} // namespace

class TestRaycastDeform : public QObject
{
    Q_OBJECT

private:
    OffscreenRenderer m_gl;
    VolumePtr m_volume;
    TransferFunction m_tf;
    Camera m_camera;

    QImage renderGl(const RenderSettings &rs, const DisplacementField *field)
    {
        m_gl.renderer().setDisplacementField(field);
        QString error;
        if (!m_gl.draw(m_camera, rs, &error))
            qWarning() << "GL draw failed:" << error;
        return m_gl.image();
    }

    void compare(const QString &name, const QImage &gl, const QImage &cpu, double minPsnr)
    {
        const double p = psnr(gl, cpu);
        if (p < minPsnr)
            QFAIL(qPrintable(QStringLiteral("%1: PSNR %2 dB < %3 dB; images in %4")
                                 .arg(name)
                                 .arg(p)
                                 .arg(minPsnr)
                                 .arg(writeDiffImages(name, gl, cpu))));
        // Not only on average: GL and CPU differ by float rounding, never by a region the shader deformed
        // differently (a stretch of ray taken without its iterations moves tissue by voxels: differences of 50+).
        const int worst = maxChannelDifference(gl, cpu);
        if (worst > maxPixelDifference)
            QFAIL(qPrintable(QStringLiteral("%1: a channel differs by %2 > %3; images in %4")
                                 .arg(name)
                                 .arg(worst)
                                 .arg(maxPixelDifference)
                                 .arg(writeDiffImages(name, gl, cpu))));
        qInfo().noquote() << name << "PSNR" << p << "dB, largest channel difference" << worst;
    }

    // A resampled frame interpolates V' between voxel centres where the reference takes the inverse at each
    // sample, and shades with V''s own central differences instead of the corrected rest gradient: the same
    // picture (PSNR) with single pixels off at steep edges, never a region drawn undeformed (that differs from
    // the reference as much as the undeformed frame does, which the callers check is below 40 dB).
    void compareResampled(const QString &name, const QImage &gl, const QImage &cpu, double minPsnr = goldenPsnr)
    {
        const double p = psnr(gl, cpu);
        int off = 0; // pixels with a channel more than resampledPixelDifference away
        for (int y = 0; y < gl.height(); ++y)
            for (int x = 0; x < gl.width(); ++x) {
                const QRgb a = gl.pixel(x, y), b = cpu.pixel(x, y);
                const int d = std::max(
                    { std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b)) });
                off += d > resampledPixelDifference ? 1 : 0;
            }
        const double share = double(off) / double(gl.width() * gl.height());
        qInfo().noquote() << name << "PSNR" << p << "dB, pixels off by more than" << resampledPixelDifference << ":"
                          << share;
        if (p < minPsnr || share > resampledPixelsOff)
            QFAIL(qPrintable(QStringLiteral("%1: PSNR %2 dB (at least %3), %4 of the pixels off by more than %5 "
                                            "(at most %6); images in %7")
                                 .arg(name)
                                 .arg(p)
                                 .arg(minPsnr)
                                 .arg(share)
                                 .arg(resampledPixelDifference)
                                 .arg(resampledPixelsOff)
                                 .arg(writeDiffImages(name, gl, cpu))));
    }

private Q_SLOTS:
    void initTestCase()
    {
        QString error;
        if (!m_gl.create(QSize(imageSize, imageSize), &error))
            QSKIP(qPrintable(QStringLiteral("no OpenGL 3.3 core context: %1").arg(error)));
        m_volume = makeShellVolume(glm::ivec3(28, 26, 30), VoxelType::UInt8, glm::dvec3(1.0, 1.1, 0.9));
        m_tf = makeTestTf(0.0, 255.0);
        m_camera = makeObliqueCamera(*m_volume);
        m_camera.azimuth(40.0); // look at the bulge side
        m_gl.renderer().setVolume(m_volume);
        m_gl.renderer().setTransferFunction(m_tf);
    }

    void deformedMatchesCpu_data()
    {
        QTest::addColumn<int>("blend");
        QTest::addColumn<bool>("shading");
        QTest::addColumn<int>("iterations");
        QTest::newRow("composite-k3") << int(BlendMode::Composite) << false << 3;
        QTest::newRow("composite-shaded-k3") << int(BlendMode::Composite) << true << 3;
        QTest::newRow("composite-shaded-k1") << int(BlendMode::Composite) << true << 1;
        QTest::newRow("mip-k3") << int(BlendMode::Maximum) << false << 3;
        QTest::newRow("iso-shaded-k2") << int(BlendMode::Isosurface) << true << 2;
        QTest::newRow("local-composite-shaded-k3") << int(BlendMode::Composite) << true << -3;
        QTest::newRow("local-iso-shaded-k3") << int(BlendMode::Isosurface) << true << -3;
        // iterations < -10: two local bulges on opposite sides, undeformed tissue between them on most rays.
        QTest::newRow("two-local-composite-shaded-k3") << int(BlendMode::Composite) << true << -13;
        QTest::newRow("two-local-composite-k3") << int(BlendMode::Composite) << false << -13;
        // iterations < -20: one local bulge on a 40^3 grid, whose cells the shader marches in blocks of two.
        QTest::newRow("local-fine-grid-composite-shaded-k3") << int(BlendMode::Composite) << true << -23;
    }

    void deformedMatchesCpu()
    {
        QFETCH(int, blend);
        QFETCH(bool, shading);
        QFETCH(int, iterations);
        // iterations < 0: a local field (most cells provably undeformed) with -iterations iterations; below -10,
        // two of them (and -iterations - 10 iterations); below -20 one on a finer grid (-iterations - 20).
        const bool local = iterations < 0;
        const bool fine = iterations < -20;
        const bool two = iterations < -10 && !fine;
        const glm::ivec3 nodes = fine ? glm::ivec3(40) : local ? glm::ivec3(17, 16, 18) : glm::ivec3(9, 8, 10);
        DisplacementField field(nodes, m_volume->geometry().boxSizeMm());
        if (two) {
            addBulge(field, glm::dvec3(0.8, 0.45, 0.6), glm::dvec3(1.0, 0.0, 0.4), 6.0, 0.6);
            addBulge(field, glm::dvec3(0.2, 0.55, 0.4), glm::dvec3(-0.5, 0.8, 0.0), 6.0, 0.6);
        } else {
            bulge(field, 7.0, local ? 1.0 : 0.0);
        }
        RenderSettings rs;
        rs.blendMode = BlendMode(blend);
        rs.shading = shading;
        rs.inverseIterations = fine ? -iterations - 20 : two ? -iterations - 10 : std::abs(iterations);
        rs.isoValue = 0.55 * 255.0;
        const QImage gl = renderGl(rs, &field);
        const QImage cpu = toQImage(CpuRayCaster(m_volume, m_tf, rs, &field).render(m_camera, imageSize, imageSize));
        const QImage undeformed = toQImage(CpuRayCaster(m_volume, m_tf, rs).render(m_camera, imageSize, imageSize));
        QVERIFY2(psnr(cpu, undeformed) < 40.0, "the deformation does not change the picture: the test shows nothing");
        compare(QString::fromLatin1(QTest::currentDataTag()), gl, cpu, goldenPsnr);
        if (local) {
            const double marked = m_gl.renderer().deformedCellFraction(shading);
            QVERIFY2(marked > 0.0 && marked < 0.75, qPrintable(QString::number(marked)));
            qInfo() << "cells marked deformed:" << marked;
        }
    }

    void skippingAgreesUnderDeformation_data()
    {
        QTest::addColumn<bool>("local");
        QTest::addColumn<int>("blend");
        QTest::newRow("global") << false << int(BlendMode::Composite);
        QTest::newRow("local") << true << int(BlendMode::Composite);
        QTest::newRow("global-mip") << false << int(BlendMode::Maximum);
        QTest::newRow("local-mip") << true << int(BlendMode::Maximum);
        QTest::newRow("global-minip") << false << int(BlendMode::Minimum);
        QTest::newRow("local-minip") << true << int(BlendMode::Minimum);
        QTest::newRow("local-average") << true << int(BlendMode::Average);
    }

    void skippingAgreesUnderDeformation()
    {
        QFETCH(bool, local);
        QFETCH(int, blend);
        DisplacementField field(
            local ? glm::ivec3(17, 16, 18) : glm::ivec3(9, 8, 10), m_volume->geometry().boxSizeMm());
        bulge(field, 5.0, local ? 1.0 : 0.0);
        RenderSettings on;
        on.blendMode = BlendMode(blend);
        on.shading = on.blendMode == BlendMode::Composite;
        RenderSettings off = on;
        off.emptySpaceSkipping = false;
        // The MinIP of this volume is its air (the ramp below the shell): a table that shows the ramp.
        TransferFunction tf = m_tf;
        if (on.blendMode == BlendMode::Minimum)
            tf.setPoints({
                { 0.0, glm::vec3(0.2f, 0.3f, 1.0f), 0.9 },
                { 25.0, glm::vec3(0.9f, 0.6f, 0.3f), 0.6 },
                { 50.0, glm::vec3(1.0f), 0.3 },
                { 255.0, glm::vec3(1.0f), 0.0 },
            });
        m_gl.renderer().setTransferFunction(tf);
        const QImage a = renderGl(on, &field);
        const double skipped = m_gl.renderer().emptyBrickFraction();
        const QImage b = renderGl(off, &field);
        m_gl.renderer().setTransferFunction(m_tf);
        QVERIFY(nonBlank(a));
        const QString name = QStringLiteral("deformed-skipping-") + QString::fromLatin1(QTest::currentDataTag());
        compare(name, a, b, skippingPsnr);
        if (on.blendMode != BlendMode::Composite) {
            // The projections' skipping (bounds gathered over what each deformed brick can read) is exact.
            const int d = maxChannelDifference(a, b);
            if (d != 0)
                QFAIL(qPrintable(QStringLiteral("%1: skipping changes the image by up to %2 levels; images in %3")
                                     .arg(name)
                                     .arg(d)
                                     .arg(writeDiffImages(name, a, b))));
            const QImage cpu = toQImage(CpuRayCaster(m_volume, tf, on, &field).render(m_camera, imageSize, imageSize));
            compare(name + QStringLiteral("-cpu"), a, cpu, goldenPsnr);
        }
        if (on.blendMode == BlendMode::Maximum)
            QVERIFY2(skipped > 0.05, qPrintable(QStringLiteral("skips only %1 of the bricks").arg(skipped)));
    }

    void splitFrameEqualsOnePass_data()
    {
        QTest::addColumn<QString>("view");
        QTest::addColumn<bool>("shading");
        QTest::addColumn<bool>("border"); // the bulge reaches the box's face: border blocks reach out to the ray bounds
        QTest::newRow("oblique") << QStringLiteral("oblique") << false << false;
        QTest::newRow("oblique, shaded, border") << QStringLiteral("oblique") << true << true;
        QTest::newRow("eye inside the deformed region, shaded") << QStringLiteral("inside") << true << false;
        QTest::newRow("orthographic, border") << QStringLiteral("ortho") << false << true;
        QTest::newRow("clip plane and half resolution, shaded") << QStringLiteral("clip-lod") << true << false;
    }

    void splitFrameEqualsOnePass()
    {
        // render/deformsplitpass.h: the pixels the deformed region's faces do not cover run the shader without its
        // deformed stretch. That is exact only if every ray that meets a deformed cell is covered, so the two-part
        // frame must equal the one-pass frame pixel for pixel, from any eye (inside the region too).
        QFETCH(QString, view);
        QFETCH(bool, shading);
        QFETCH(bool, border);
        DisplacementField field(glm::ivec3(17, 16, 18), m_volume->geometry().boxSizeMm());
        if (border)
            addBulge(field, glm::dvec3(0.95, 0.5, 0.55), glm::dvec3(1.0, 0.0, 0.4), 6.0, 0.8);
        else
            addBulge(field, glm::dvec3(0.7, 0.5, 0.55), glm::dvec3(0.6, 0.3, 0.4), 5.0, 0.6);
        RenderSettings rs;
        rs.shading = shading;
        const Camera saved = m_camera;
        const VolumeGeometry &g = m_volume->geometry();
        if (view == QLatin1String("inside")) {
            m_camera.position = g.indexToPhysical(glm::dvec3(0.7, 0.5, 0.55) * glm::dvec3(g.dims));
            m_camera.focalPoint = g.indexToPhysical(0.5 * glm::dvec3(g.dims));
            m_camera.viewAngleDeg = 80.0;
        } else if (view == QLatin1String("ortho")) {
            m_camera.orthographic = true;
            m_camera.parallelScale = 20.0;
        } else if (view == QLatin1String("clip-lod")) {
            rs.clip.enabled = true;
            rs.clip.point = g.indexToPhysical(0.6 * glm::dvec3(g.dims));
            rs.clip.normal = glm::normalize(glm::dvec3(-1.0, 0.3, 0.2));
            rs.lodResolutionScale = 0.5;
        }
        m_gl.renderer().setDeformSplit(false);
        const QImage one = renderGl(rs, &field);
        QVERIFY(!m_gl.renderer().lastFrameSplit());
        m_gl.renderer().setDeformSplit(true);
        const QImage two = renderGl(rs, &field);
        const bool split = m_gl.renderer().lastFrameSplit();
        const std::int64_t triangles = m_gl.renderer().deformedRegionTriangles();
        const QImage undeformed = renderGl(rs, nullptr);
        m_camera = saved;
        QVERIFY2(split && triangles > 0, "the frame was not drawn in two parts");
        QVERIFY2(psnr(one, undeformed) < 45.0, "the deformation does not change the picture: the test shows nothing");
        const int worst = maxChannelDifference(one, two);
        qInfo("%lld triangles; largest difference %d", qlonglong(triangles), worst);
        if (worst != 0)
            QFAIL(qPrintable(QStringLiteral("split and one-pass frames differ by %1; images in %2")
                                 .arg(worst)
                                 .arg(writeDiffImages(QString::fromLatin1(QTest::currentDataTag()), two, one))));
    }

    void zeroFieldIsIdenticalToNone()
    {
        DisplacementField zero(glm::ivec3(9, 8, 10), m_volume->geometry().boxSizeMm());
        for (bool shade : { false, true }) {
            RenderSettings rs;
            rs.shading = shade;
            const QImage none = renderGl(rs, nullptr);
            const QImage withZero = renderGl(rs, &zero);
            QCOMPARE(withZero, none);
        }
    }

    // Tissue carried into air must keep its bricks from being skipped: a bright plateau pushed 6 mm into the air
    // behind a ball, seen through the ball. A ray's maximum from the ball beats the air's rest bound, so only the
    // bounds gathered over what each deformed brick reads (gatherRanges) keep the moved plateau in the picture.
    void projectionSkippingFollowsMovedTissue_data()
    {
        QTest::addColumn<int>("blend");
        QTest::newRow("mip") << int(BlendMode::Maximum);
        QTest::newRow("minip") << int(BlendMode::Minimum);
    }

    void projectionSkippingFollowsMovedTissue()
    {
        QFETCH(int, blend);
        const bool maximum = BlendMode(blend) == BlendMode::Maximum;
        VolumeGeometry g;
        g.dims = glm::ivec3(40, 36, 32);
        VolumePtr v = Volume::create(g, VoxelType::UInt8);
        // MinIP: the mirror, a dark plateau in bright "air".
        const double air = maximum ? 30.0 : 225.0;
        for (int k = 0; k < g.dims.z; ++k)
            for (int j = 0; j < g.dims.y; ++j)
                for (int i = 0; i < g.dims.x; ++i) {
                    const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(g.dims) * 2.0 - 1.0;
                    double s = air;
                    if (glm::length(p - glm::dvec3(-0.2, 0.0, 0.0)) < 0.45)
                        s = 128.0 + 25.0 * std::sin(7.0 * p.y) * std::cos(5.0 * p.z);
                    if (glm::length(p - glm::dvec3(0.42, 0.0, 0.0)) < 0.2)
                        s = maximum ? 255.0 : 0.0;
                    v->setValue(i, j, k, s);
                }
        v->markModified();
        TransferFunction tf;
        if (maximum)
            tf.setPoints({ { 0.0, glm::vec3(0.0f), 0.0 }, { 40.0, glm::vec3(0.4f, 0.2f, 0.1f), 0.0 },
                { 255.0, glm::vec3(1.0f), 0.9 } });
        else
            tf.setPoints({ { 0.0, glm::vec3(0.2f, 0.4f, 1.0f), 0.9 }, { 215.0, glm::vec3(0.9f, 0.6f, 0.3f), 0.2 },
                { 255.0, glm::vec3(1.0f), 0.0 } });
        DisplacementField field(glm::ivec3(17, 16, 15), g.boxSizeMm());
        addBulge(field, glm::dvec3(0.71, 0.5, 0.5), glm::dvec3(1.0, 0.0, 0.0), 6.0, 1.0);
        const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
        Camera camera;
        camera.setStandardView(StandardView::Right, centre, 0.5 * glm::length(g.boxSizeMm())); // looking along +x
        camera.azimuth(12.0);
        camera.elevation(8.0);
        RenderSettings on;
        on.blendMode = BlendMode(blend);
        on.inverseIterations = 3;
        RenderSettings off = on;
        off.emptySpaceSkipping = false;
        m_gl.renderer().setVolume(v);
        m_gl.renderer().setTransferFunction(tf);
        m_gl.renderer().setDisplacementField(&field);
        QString error;
        QVERIFY2(m_gl.draw(camera, on, &error), qPrintable(error));
        const QImage a = m_gl.image();
        QVERIFY2(m_gl.draw(camera, off, &error), qPrintable(error));
        const QImage b = m_gl.image();
        m_gl.renderer().setVolume(m_volume);
        m_gl.renderer().setTransferFunction(m_tf);
        m_gl.renderer().setDisplacementField(nullptr);
        const QImage cpu = toQImage(CpuRayCaster(v, tf, on, &field).render(camera, imageSize, imageSize));
        const QImage rest = toQImage(CpuRayCaster(v, tf, on).render(camera, imageSize, imageSize));
        QVERIFY2(psnr(cpu, rest) < 40.0, "the deformation does not change the picture: the test shows nothing");
        const int d = maxChannelDifference(a, b);
        if (d != 0)
            QFAIL(qPrintable(QStringLiteral("skipping changes the image by up to %1 levels; images in %2")
                                 .arg(d)
                                 .arg(writeDiffImages(QStringLiteral("moved-tissue"), a, b))));
        // Against the reference by PSNR only: a ray grazing the box's silhouette may take one sample more or less
        // in single precision than in the reference, and the MinIP's air is bright (one pixel, 35 levels).
        const double p = psnr(a, cpu);
        QVERIFY2(p >= goldenPsnr,
            qPrintable(QStringLiteral("against the reference: %1 dB; images in %2")
                           .arg(p)
                           .arg(writeDiffImages(QStringLiteral("moved-tissue-cpu"), a, cpu))));
        qInfo() << "PSNR to the reference" << p;
    }

    void gpuAllocationFailureIsReportedAndRecovered()
    {
        // A GPU out of memory for the deformation's textures: the frame is drawn undeformed with a notice in
        // words, nothing is lost, and the next frame that can allocate shows the deformation again.
        DisplacementField field(glm::ivec3(11, 10, 12), m_volume->geometry().boxSizeMm());
        bulge(field, 3.0);
        RenderSettings rs;
        const QImage undeformed = renderGl(rs, nullptr);
        QVERIFY(m_gl.renderer().notice().isEmpty());
        simulateTextureAllocationFailures(1);
        const QImage failed = renderGl(rs, &field);
        const QString notice = m_gl.renderer().notice();
        QVERIFY2(notice.contains(QStringLiteral("Deformation not shown"))
                && notice.contains(QStringLiteral("out of GPU memory")),
            qPrintable(notice));
        QCOMPARE(failed, undeformed);
        const QImage recovered = renderGl(rs, &field);
        QVERIFY2(m_gl.renderer().notice().isEmpty(), qPrintable(m_gl.renderer().notice()));
        DisplacementField same = field; // a fresh field object: uploads from scratch, as if nothing had failed
        const QImage deformed = renderGl(rs, &same);
        QVERIFY(psnr(deformed, undeformed) < 60.0);
        QCOMPARE(recovered, deformed); // the bulge is back
        // The occupancy texture: the frame goes without skipping, which gives the same image.
        renderGl(rs, nullptr);
        m_gl.renderer().setTransferFunction(makeTestTf(0.0, 250.0)); // a new classification uploads the occupancy
        const QImage reference = renderGl(rs, nullptr);
        m_gl.renderer().setTransferFunction(m_tf);
        renderGl(rs, nullptr);
        m_gl.renderer().setTransferFunction(makeTestTf(0.0, 250.0));
        simulateTextureAllocationFailures(1);
        const QImage noSkipping = renderGl(rs, nullptr);
        QVERIFY2(
            m_gl.renderer().notice().contains(QStringLiteral("skipping off")), qPrintable(m_gl.renderer().notice()));
        QCOMPARE(noSkipping, reference);
        renderGl(rs, nullptr);
        QVERIFY(m_gl.renderer().notice().isEmpty());
        m_gl.renderer().setTransferFunction(m_tf);
        simulateTextureAllocationFailures(0);
    }

    void dirtyBoxUploadsOnlyThatBox()
    {
        DisplacementField field(glm::ivec3(9, 8, 10), m_volume->geometry().boxSizeMm());
        bulge(field, 3.0);
        RenderSettings rs;
        renderGl(rs, &field);
        const std::int64_t before = m_gl.renderer().uploadedDisplacementNodes();
        // Change a 2x3x2 block of nodes and report just that box.
        for (int c = 4; c <= 5; ++c)
            for (int b = 2; b <= 4; ++b)
                for (int a = 6; a <= 7; ++a)
                    field.set(
                        field.nodeIndex(a, b, c), field.at(field.nodeIndex(a, b, c)) + glm::vec3(0.0f, 1.5f, 0.0f));
        field.touch();
        m_gl.renderer().displacementChanged(glm::ivec3(6, 2, 4), glm::ivec3(7, 4, 5));
        const QImage gl = renderGl(rs, &field);
        // The box grown by one node on each side (clamped to the grid): the shading correction C takes central
        // differences of u, so the neighbours of changed nodes change too.
        QCOMPARE(m_gl.renderer().uploadedDisplacementNodes() - before, std::int64_t(4 * 5 * 4));
        const QImage cpu = toQImage(CpuRayCaster(m_volume, m_tf, rs, &field).render(m_camera, imageSize, imageSize));
        compare(QStringLiteral("dirty-box"), gl, cpu, goldenPsnr);
    }

    void pickSeesTheDeformedVolume()
    {
        // Push the whole volume 6 mm along +x: the first visible point along a ray parallel to x moves with it.
        DisplacementField field(glm::ivec3(4, 4, 4), m_volume->geometry().boxSizeMm());
        for (std::int64_t i = 0; i < field.nodeCount(); ++i)
            field.set(i, glm::vec3(6.0f, 0.0f, 0.0f));
        field.touch();
        const VolumeGeometry &g = m_volume->geometry();
        const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
        Ray ray;
        ray.origin = centre + glm::dvec3(200.0, 0.0, 0.0);
        ray.direction = glm::dvec3(-1.0, 0.0, 0.0);
        const auto rest = CpuRayCaster(m_volume, m_tf, RenderSettings {}).pickFirstVisible(ray);
        const auto moved = CpuRayCaster(m_volume, m_tf, RenderSettings {}, &field).pickFirstVisible(ray);
        QVERIFY(rest && moved);
        QVERIFY2(std::abs((moved->x - rest->x) - 6.0) < 0.75, qPrintable(QString::number(moved->x - rest->x)));
    }

    // A local dent well inside the box, so nothing is carried out of it and the deformation can be resampled;
    // gentle enough not to fold (the inverse diverges where a field folds, and then nothing is resampled).
    static DisplacementField innerDent(const Volume &v)
    {
        DisplacementField field(glm::ivec3(17, 16, 18), v.geometry().boxSizeMm());
        addBulge(field, glm::dvec3(0.55, 0.5, 0.55), glm::dvec3(-1.0, 0.5, 0.5), 5.0, 1.2);
        return field;
    }

    void resampledFrameMatchesCpu_data()
    {
        QTest::addColumn<int>("blend");
        QTest::addColumn<bool>("shading");
        QTest::newRow("composite") << int(BlendMode::Composite) << false;
        QTest::newRow("composite-shaded") << int(BlendMode::Composite) << true;
        QTest::newRow("iso-shaded") << int(BlendMode::Isosurface) << true;
    }

    void resampledFrameMatchesCpu()
    {
        // render/resampleddeformation.h: a still field drawn from its resampled region shows what the inverse at
        // every sample (the CPU reference) shows, within the interpolation of V' between voxel centres.
        QFETCH(int, blend);
        QFETCH(bool, shading);
        const DisplacementField field = innerDent(*m_volume);
        glm::dvec3 outLo, outHi;
        outwardExtentMm(field, outLo, outHi);
        QCOMPARE(glm::max(outLo, outHi), glm::dvec3(0.0));
        RenderSettings rs;
        rs.blendMode = BlendMode(blend);
        rs.shading = shading;
        rs.isoValue = 0.55 * 255.0;
        rs.resampleSettledDeformation = true;
        const QImage gl = renderGl(rs, &field);
        QVERIFY(m_gl.renderer().lastFrameResampled());
        QVERIFY(!m_gl.renderer().resampledBox().isEmpty());
        const QImage cpu = toQImage(CpuRayCaster(m_volume, m_tf, rs, &field).render(m_camera, imageSize, imageSize));
        const QImage undeformed = toQImage(CpuRayCaster(m_volume, m_tf, rs).render(m_camera, imageSize, imageSize));
        const double moved = psnr(cpu, undeformed);
        qInfo() << "deformed against undeformed" << moved << "dB";
        QVERIFY2(moved < 40.0, "the deformation does not change the picture: the test shows nothing");
        // An isosurface's hit moves to the neighbouring sample where V' between voxel centres crosses the threshold a
        // little earlier or later: more pixels change a little (still 3 dB closer than the undeformed frame).
        compareResampled(QStringLiteral("resampled-") + QString::fromLatin1(QTest::currentDataTag()), gl, cpu,
            rs.blendMode == BlendMode::Isosurface ? 33.0 : goldenPsnr);
    }

    void resampledFrameIsTheUndeformedFrameOfTheResampledVolume_data()
    {
        QTest::addColumn<int>("blend");
        QTest::addColumn<bool>("shading");
        QTest::addColumn<bool>("skipping");
        QTest::newRow("composite") << int(BlendMode::Composite) << false << true;
        QTest::newRow("composite-shaded") << int(BlendMode::Composite) << true << true;
        QTest::newRow("composite-shaded-no-skipping") << int(BlendMode::Composite) << true << false;
        QTest::newRow("iso-shaded") << int(BlendMode::Isosurface) << true << false;
        QTest::newRow("average") << int(BlendMode::Average) << false << true;
    }

    void resampledFrameIsTheUndeformedFrameOfTheResampledVolume()
    {
        // The volume, neighbour and occupancy textures patched in place must hold exactly what they would for a
        // volume that is the resampling everywhere: the same frame, pixel for pixel.
        QFETCH(int, blend);
        QFETCH(bool, shading);
        QFETCH(bool, skipping);
        const DisplacementField field = innerDent(*m_volume);
        RenderSettings rs;
        rs.blendMode = BlendMode(blend);
        rs.isoValue = 0.55 * 255.0;
        rs.shading = shading;
        rs.emptySpaceSkipping = skipping;
        rs.resampleSettledDeformation = true;
        const QImage resampled = renderGl(rs, &field);
        QVERIFY(m_gl.renderer().lastFrameResampled());
        const VoxelBox box = m_gl.renderer().resampledBox();
        const VolumePtr values = DeformedResample::resample(*m_volume, field, box, box, rs.inverseIterations);
        QVERIFY(values);
        VolumePtr whole = Volume::create(m_volume->geometry(), m_volume->voxelType());
        std::memcpy(whole->data(), m_volume->data(), std::size_t(m_volume->byteSize()));
        for (int z = box.lo.z; z <= box.hi.z; ++z)
            for (int y = box.lo.y; y <= box.hi.y; ++y)
                for (int x = box.lo.x; x <= box.hi.x; ++x)
                    whole->setValue(x, y, z, values->value(x - box.lo.x, y - box.lo.y, z - box.lo.z));
        whole->markModified();
        m_gl.renderer().setVolume(whole);
        const QImage direct = renderGl(rs, nullptr);
        m_gl.renderer().setVolume(m_volume);
        QVERIFY(nonBlank(direct));
        const int d = maxChannelDifference(resampled, direct);
        if (d != 0)
            QFAIL(qPrintable(QStringLiteral("differs by up to %1 levels; images in %2")
                                 .arg(d)
                                 .arg(writeDiffImages(QStringLiteral("resampled-direct"), resampled, direct))));
    }

    void restoringTheVolumeAfterAResampledFrameIsExact()
    {
        // After resampled frames, a frame that needs the inverse (MIP, or the field moving again) and an
        // undeformed one read the volume's own voxels again: the same pixels as before any resampling.
        DisplacementField field = innerDent(*m_volume);
        RenderSettings live;
        live.shading = true;
        RenderSettings resampled = live;
        resampled.resampleSettledDeformation = true;
        RenderSettings mip = resampled;
        mip.blendMode = BlendMode::Maximum;
        m_gl.renderer().setVolume(m_volume);
        const QImage liveBefore = renderGl(live, &field);
        const QImage mipBefore = renderGl(mip, &field);
        const QImage undeformedBefore = renderGl(live, nullptr);
        const QImage a = renderGl(resampled, &field);
        QVERIFY(m_gl.renderer().lastFrameResampled());
        QCOMPARE(maxChannelDifference(renderGl(mip, &field), mipBefore), 0);
        QVERIFY(!m_gl.renderer().lastFrameResampled());
        renderGl(resampled, &field);
        QCOMPARE(maxChannelDifference(renderGl(live, &field), liveBefore), 0);
        renderGl(resampled, &field);
        QCOMPARE(maxChannelDifference(renderGl(live, nullptr), undeformedBefore), 0);
        // The field moves on: the next resampled frame is of the new field, not the kept one.
        addBulge(field, glm::dvec3(0.38, 0.5, 0.5), glm::dvec3(1.0, 0.0, 0.0), 2.0, 0.95);
        const QImage moved = renderGl(resampled, &field);
        QVERIFY(m_gl.renderer().lastFrameResampled());
        const QImage movedLive = renderGl(live, &field);
        QVERIFY(maxChannelDifference(moved, a) > 0);
        compareResampled(QStringLiteral("resampled-after-move"), moved, movedLive);
    }

    void largeRegionIsResampledOnAWorkerThread()
    {
        // More voxels to invert than a frame should wait for (ResampledDeformation::waitVoxels): frames take the
        // inverse until the worker is done, then the renderer says so and the next frame is resampled.
        const VolumePtr big = makeShellVolume(glm::ivec3(256, 256, 64), VoxelType::UInt8);
        DisplacementField field(glm::ivec3(17, 17, 9), big->geometry().boxSizeMm());
        addBulge(field, glm::dvec3(0.5, 0.5, 0.5), glm::dvec3(1.0, 0.3, 0.0), 3.0, 1.3);
        glm::dvec3 outLo, outHi;
        outwardExtentMm(field, outLo, outHi);
        QCOMPARE(glm::max(outLo, outHi), glm::dvec3(0.0));
        Camera camera = makeObliqueCamera(*big);
        m_gl.renderer().setVolume(big);
        m_gl.renderer().setDisplacementField(&field);
        RenderSettings rs;
        rs.resampleSettledDeformation = true;
        QSignalSpy ready(&m_gl.renderer(), &VolumeRenderer::resampledReady);
        QString error;
        QVERIFY(m_gl.draw(camera, rs, &error));
        QVERIFY2(!m_gl.renderer().lastFrameResampled(), "a region this large was resampled while the frame waited");
        const QImage live = m_gl.image();
        QVERIFY(ready.wait(20000));
        QVERIFY(m_gl.draw(camera, rs, &error));
        QVERIFY(m_gl.renderer().lastFrameResampled());
        const QImage resampled = m_gl.image();
        m_gl.renderer().setVolume(m_volume);
        QVERIFY(nonBlank(live));
        compareResampled(QStringLiteral("resampled-on-worker"), resampled, live);
    }
};

QTEST_MAIN(TestRaycastDeform)
#include "tst_raycastdeform.moc"
