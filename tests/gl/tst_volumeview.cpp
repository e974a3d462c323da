// SPDX-License-Identifier: MIT
// The QOpenGLWidget front end: renders what the renderer renders, orbit/pan/zoom input, LOD on drag,
// standard views and picking helpers.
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

private Q_SLOTS:
    void initTestCase()
    {
        if (QGuiApplication::platformName() == QLatin1String("offscreen"))
            QSKIP("QOpenGLWidget needs a windowing platform (run under xvfb-run)");
        m_volume = makeShellVolume(glm::ivec3(24, 26, 22), VoxelType::UInt8);
        m_view = std::make_unique<VolumeView>();
        m_view->resize(64, 64);
        m_view->setVolume(m_volume);
        m_view->setTransferFunction(makeTestTf(0.0, 255.0));
        m_view->show();
        if (!QTest::qWaitForWindowExposed(m_view.get()))
            QSKIP("no window could be shown");
        if (!m_view->renderer().isInitialized())
            QSKIP("no OpenGL 3.3 core context for the view");
    }

    void grabMatchesCpuReference()
    {
        m_view->camera() = makeObliqueCamera(*m_volume);
        m_view->cameraChanged();
        const QImage gl = m_view->grabFramebuffer().convertToFormat(QImage::Format_RGB32);
        const QSize s = gl.size();
        const QImage cpu = toQImage(CpuRayCaster(m_volume, m_view->transferFunction(), m_view->renderSettings()).render(m_view->camera(), s.width(), s.height()));
        // 35 dB as in tst_raycastgolden: same samples, llvmpipe's 8-bit filter weights.
        const double p = psnr(gl, cpu);
        QVERIFY2(p >= 35.0, qPrintable(QStringLiteral("PSNR %1; images in %2").arg(p).arg(writeDiffImages(QStringLiteral("view"), gl, cpu))));
    }

    void dragOrbitsAndTogglesLod()
    {
        const Camera before = m_view->camera();
        QSignalSpy frames(m_view.get(), &VolumeView::frameRendered);
        QTest::mousePress(m_view.get(), Qt::LeftButton, {}, QPoint(20, 30));
        QVERIFY(m_view->interacting());
        QMouseEvent move(QEvent::MouseMove, QPointF(40, 30), m_view->mapToGlobal(QPointF(40, 30)), Qt::NoButton, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(m_view.get(), &move);
        QTest::mouseRelease(m_view.get(), Qt::LeftButton, {}, QPoint(40, 30));
        QVERIFY(!m_view->interacting());
        QVERIFY(glm::length(m_view->camera().position - before.position) > 1e-3);
        QVERIFY(glm::length(m_view->camera().focalPoint - before.focalPoint) < 1e-9); // orbit keeps the focus
        m_view->grabFramebuffer();
        m_view->grabFramebuffer();
        QVERIFY(frames.count() >= 1); // GL timer results arrive one frame late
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
