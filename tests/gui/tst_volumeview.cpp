// SPDX-License-Identifier: MIT
// The QOpenGLWidget front end (a widget test): renders what the renderer renders, orbit input and the level of
// detail it turns on, the view it opens in, standard views and picking helpers. Only the tests that draw need GL.
#include "common/renderfixtures.h"
#include "core/raycast/cpuraycaster.h"
#include "ui/views/volumeview.h"

#include <QApplication>
#include <QSignalSpy>
#include <QtTest>

using namespace palpate;
using namespace palpate::test;

class TestVolumeView : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<VolumeView> m_view;
    VolumePtr m_volume;

private:
    // Why the view cannot draw here, or empty when it can: the GL tests skip with it, the others need no frame.
    QString glUnavailable()
    {
        if (QGuiApplication::platformName() == QLatin1String("offscreen"))
            return QStringLiteral("QOpenGLWidget needs a windowing platform (run under xvfb-run)");
        if (!m_view->isVisible()) {
            m_view->show();
            if (!QTest::qWaitForWindowExposed(m_view.get()))
                return QStringLiteral("no window could be shown");
        }
        if (!m_view->renderer().isInitialized())
            return QStringLiteral("no OpenGL 3.3 core context for the view");
        return {};
    }

private Q_SLOTS:
    void initTestCase()
    {
        m_volume = makeShellVolume(glm::ivec3(24, 26, 22), VoxelType::UInt8);
        m_view = std::make_unique<VolumeView>();
        m_view->resize(160, 160); // large enough that a frame costs llvmpipe more than the 1 ms LOD target below
        m_view->setVolume(m_volume);
        m_view->setTransferFunction(makeTestTf(0.0, 255.0));
    }

    void grabMatchesCpuReference()
    {
        if (const QString why = glUnavailable(); !why.isEmpty())
            QSKIP(qPrintable(why));
        m_view->camera() = makeObliqueCamera(*m_volume);
        m_view->cameraChanged();
        const QImage gl = m_view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const QSize s = gl.size();
        const QImage cpu = toQImage(CpuRayCaster(m_volume, m_view->transferFunction(), m_view->renderSettings())
                                        .render(m_view->camera(), s.width(), s.height()));
        // 35 dB as in tst_raycastgolden: same samples, llvmpipe's 8-bit filter weights.
        const double p = psnr(gl, cpu);
        QVERIFY2(p >= 35.0,
            qPrintable(
                QStringLiteral("PSNR %1; images in %2").arg(p).arg(writeDiffImages(QStringLiteral("view"), gl, cpu))));
    }

    void dragOrbitsAndTogglesLod()
    {
        if (const QString why = glUnavailable(); !why.isEmpty())
            QSKIP(qPrintable(why));
        const RenderSettings saved = m_view->renderSettings();
        RenderSettings s = saved;
        s.targetFrameMs = 1.0; // no frame here is that fast: while dragging the level of detail must lower the scale
        m_view->setRenderSettings(s);
        const Camera before = m_view->camera();
        QSignalSpy completed(m_view.get(), &VolumeView::frameCompleted);
        QTRY_VERIFY_WITH_TIMEOUT(completed.count() >= 1, 10000); // a full-quality frame, over 1 ms
        completed.clear();
        QTest::mousePress(m_view.get(), Qt::LeftButton, {}, QPoint(20, 30));
        QVERIFY(m_view->interacting());
        // The last full-quality frame cost more than the target: the drag starts below full resolution.
        const LodController &lod = m_view->levelOfDetail();
        const double startScale = lod.resolutionScale(), startSample = lod.sampleScale();
        QVERIFY2(startScale < 0.99, qPrintable(QString::number(startScale)));
        QMouseEvent move(QEvent::MouseMove, QPointF(40, 30), m_view->mapToGlobal(QPointF(40, 30)), Qt::NoButton,
            Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_view.get(), &move);
        // Each interactive frame feeds its cost to the level of detail, which asks for the next frame while the
        // scale changes: the level falls further without further input (unless it started at its floor).
        const auto atFloor = [&] {
            return lod.resolutionScale() == LodController::minResolution
                && lod.sampleScale() == LodController::maxSampleScale;
        };
        QTRY_VERIFY_WITH_TIMEOUT(completed.count() >= 1
                && (lod.resolutionScale() < startScale - 1e-9 || lod.sampleScale() > startSample + 1e-9 || atFloor()),
            10000);
        const int dragFrames = int(completed.count());
        QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, QPoint(40, 30));
        QVERIFY(!m_view->interacting());
        QCOMPARE(m_view->levelOfDetail().resolutionScale(), 1.0); // released: full quality again
        QCOMPARE(m_view->levelOfDetail().sampleScale(), 1.0);
        QTRY_VERIFY_WITH_TIMEOUT(completed.count() > dragFrames, 10000); // and a refined frame is drawn
        QVERIFY(glm::length(m_view->camera().position - before.position) > 1e-3);
        QVERIFY(glm::length(m_view->camera().focalPoint - before.focalPoint) < 1e-9); // orbit keeps the focus
        m_view->setRenderSettings(saved);
    }

    void opensInTheAnteriorViewAndHomeReturnsThere()
    {
        VolumeView view;
        view.setVolume(m_volume);
        const VolumeGeometry &g = m_volume->geometry();
        const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
        auto isAnterior = [&](const Camera &c) {
            return glm::dot(c.direction(), glm::dvec3(0, 1, 0)) > 0.999999
                && glm::dot(c.up(), glm::dvec3(0, 0, 1)) > 0.999999;
        };
        QVERIFY(isAnterior(view.camera()));
        QVERIFY(glm::length(view.camera().focalPoint - centre) < 1e-9);
        QVERIFY(isAnterior(Camera {})); // a default camera too, before any volume frames it
        view.camera().orbit(40.0, -25.0);
        view.camera().pan(glm::dvec2(0.3, 0.1), 1.0);
        QVERIFY(!isAnterior(view.camera()));
        view.resetCamera(); // Home
        QVERIFY(isAnterior(view.camera()));
        Camera anterior;
        anterior.setStandardView(StandardView::Anterior, centre, 0.5 * glm::length(g.boxSizeMm()));
        QVERIFY(glm::length(view.camera().position - anterior.position) < 1e-9);
    }

    void standardViewsHaveTheirLpsMeaning()
    {
        m_view->setStandardView(StandardView::Anterior);
        QVERIFY(glm::dot(m_view->camera().direction(), glm::dvec3(0, 1, 0)) > 0.999); // from -Y toward +Y
        QVERIFY(glm::dot(m_view->camera().up(), glm::dvec3(0, 0, 1)) > 0.999);
        m_view->setStandardView(StandardView::Left);
        QVERIFY(glm::dot(m_view->camera().direction(), glm::dvec3(-1, 0, 0)) > 0.999); // eye on the patient's left (+X)
        m_view->setStandardView(StandardView::Superior);
        QVERIFY(glm::dot(m_view->camera().direction(), glm::dvec3(0, 0, -1)) > 0.999);
    }

    void pickingHelpers()
    {
        m_view->setStandardView(StandardView::Anterior);
        const QPointF centre(m_view->width() / 2.0, m_view->height() / 2.0);
        const Ray ray = m_view->pixelRay(centre);
        const auto entry = m_view->rayEntry(ray);
        QVERIFY(entry.has_value());
        const VolumeGeometry &g = m_volume->geometry();
        QVERIFY(std::abs(entry->y - (g.origin.y - 0.5 * g.spacing.y)) < 1e-6); // the anterior (-Y) face of the box
        const auto hit = m_view->pickFirstVisible(centre);
        QVERIFY(hit.has_value());
        QVERIFY(hit->y > entry->y);
    }
};

int main(int argc, char **argv)
{
    // As in the application's main(): every context (the widget's and the window's compositor's) must be
    // 3.3 core so they can share the widget's texture.
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    QSurfaceFormat::setDefaultFormat(format);
    // CTest sets QT_QPA_PLATFORM=offscreen, where Qt 6.4 has no QOpenGLWidget (and crashes composing one):
    // with an X display (xvfb-run) use it instead.
    if (qgetenv("QT_QPA_PLATFORM") == "offscreen" && !qgetenv("DISPLAY").isEmpty())
        qputenv("QT_QPA_PLATFORM", "xcb");
    QApplication app(argc, argv);
    TestVolumeView test;
    QTEST_SET_MAIN_SOURCE_PATH
    return QTest::qExec(&test, argc, argv);
}
#include "tst_volumeview.moc"
