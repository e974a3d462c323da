// SPDX-License-Identifier: MIT
// An oracle that is not the code under test: scenes whose images are known in closed form, checked pixel by pixel
// against both renderers (the CPU reference and the GL ray caster). The golden tests compare the two with each
// other, and they share the ray set-up and the baked TF table; here the expected value comes from the
// emission-absorption integral, the chord length of a sphere, or the maximum of a linear ramp, computed from
// the scene's definition alone (the camera's pixel rays are the only thing taken from the code: that is what
// a pixel means).
//
// Tolerances: 1.5 grey levels of 8-bit rounding, plus what sampling can legitimately change — the renderers take
// samples every sampleDistance mm from where the ray enters the box, so a length they integrate is the true
// one to within one sample at each end. Each check allows exactly that (the integral over l - 2 steps and l + 2
// steps), no more.
#include "common/renderfixtures.h"
#include "core/raycast/cpuraycaster.h"
#include "render/offscreenrenderer.h"

#include <QtTest>

#include <cmath>

using namespace palpate;
using namespace palpate::test;

namespace {

constexpr int kSize = 64;
constexpr double kStep = 0.25; // sample distance, in mm (all scenes have a smallest spacing of 1 mm)
constexpr double kRoundingLevels = 1.5;
const glm::vec3 kColour(1.0f, 0.5f, 0.25f);

// Opacity of a path of length l through a medium of opacity a per unit length u (the TF's convention).
double pathOpacity(double a, double l, double u)
{
    return 1.0 - std::pow(1.0 - a, std::max(l, 0.0) / u);
}

glm::dvec3 boxCentre(const VolumeGeometry &g)
{
    return g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
}

Camera orthographicView(const VolumeGeometry &g, StandardView view)
{
    Camera c;
    c.setStandardView(view, boxCentre(g), 0.5 * glm::length(g.boxSizeMm()));
    c.orthographic = true;
    return c;
}

// The ray through the centre of pixel (x, y from the top), as the image's pixel grid defines it.
Ray pixelRay(const Camera &c, int x, int y)
{
    const glm::dvec2 ndc((x + 0.5) / kSize * 2.0 - 1.0, 1.0 - (y + 0.5) / kSize * 2.0);
    return c.rayThrough(ndc, 1.0);
}

struct Expected
{
    bool checked = false; // pixels near edges, where the closed form does not hold to a pixel, are not
    glm::dvec3 rgb { 0.0 }; // 0..255
    double tolerance = kRoundingLevels;
};

struct Scene
{
    VolumePtr volume;
    TransferFunction tf;
    RenderSettings settings;
    Camera camera;
    std::function<Expected(const Ray &)> expected;
    // What the GL renderer may add, in grey levels: llvmpipe filters an 8-bit volume texture in 8-bit precision,
    // so an interpolated value is within one step of the voxel type (the CPU interpolates in double).
    double glFilterLevels = 0.0;
};

// A box of constant colour and opacity a per mm, seen along one axis: every ray inside its cross-section
// crosses the full depth L, and its composite is colour * (1 - (1 - a)^L).
Scene constantSlab(StandardView view)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(16, 16, 12);
    g.spacing = glm::dvec3(1.0, 1.5, 2.5); // depths 16, 24, 30 mm along x, y, z
    g.origin = glm::dvec3(-7.0, 3.0, 11.0);
    Scene s;
    s.volume = Volume::create(g, VoxelType::UInt8);
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i)
                s.volume->setValue(i, j, k, (i + 3 * j + 7 * k) % 200); // the TF is constant: values do not matter
    s.volume->markModified();
    const double a = 0.04;
    s.tf.setPoints({ { 0.0, kColour, a }, { 255.0, kColour, a } });
    s.settings.sampleDistance = kStep;
    s.settings.opacityUnitDistance = 1.0; // opacity a per 1 mm (the smallest spacing)
    s.camera = orthographicView(g, view);
    const int depthAxis = view == StandardView::Left || view == StandardView::Right ? 0
        : view == StandardView::Anterior || view == StandardView::Posterior         ? 1
                                                                                    : 2;
    const double depth = g.dims[depthAxis] * g.spacing[depthAxis];
    s.expected = [g, depthAxis, depth, a](const Ray &ray) {
        Expected e;
        const glm::dvec3 idx = g.physicalToIndex(ray.origin);
        for (int axis = 0; axis < 3; ++axis)
            if (axis != depthAxis && (idx[axis] < 0.5 || idx[axis] > g.dims[axis] - 1.5))
                return e; // within a voxel of the box's side: the ray may graze it
        e.checked = true;
        const double alpha = pathOpacity(a, depth, 1.0);
        e.rgb = glm::dvec3(kColour) * alpha * 255.0;
        const double sampling = pathOpacity(a, depth + 2 * kStep, 1.0) - pathOpacity(a, depth - 2 * kStep, 1.0);
        e.tolerance = kRoundingLevels + 255.0 * sampling;
        return e;
    };
    return s;
}

// The signed distance to a sphere's surface (positive inside), stored in hundredths of a mm, so the TF's
// step at 0 is the sphere. Trilinear interpolation of a distance is within h^2 / 8R of it (0.005 mm here).
VolumePtr sphereVolume(const glm::dvec3 &centreIndex, double radius)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(40, 40, 40);
    g.origin = glm::dvec3(12.0, -30.0, 4.0);
    VolumePtr v = Volume::create(g, VoxelType::Int16);
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i)
                v->setValue(i, j, k, 100.0 * (radius - glm::length(glm::dvec3(i, j, k) - centreIndex)));
    v->markModified();
    return v;
}

// Distance from a point to a ray's line.
double distanceToRay(const Ray &ray, const glm::dvec3 &p)
{
    const glm::dvec3 d = p - ray.origin;
    return glm::length(d - glm::dot(d, ray.direction) * ray.direction);
}

// Composite through a sphere of opacity a per mm, clear outside: the opacity follows the chord 2 sqrt(R^2 - d^2).
Scene sphereChord()
{
    const glm::dvec3 centreIndex(19.3, 20.1, 19.6);
    const double radius = 14.0, a = 0.03;
    Scene s;
    s.volume = sphereVolume(centreIndex, radius);
    s.tf.setPoints({ { -0.5, kColour, 0.0 }, { 0.5, kColour, a } });
    s.settings.sampleDistance = kStep;
    s.camera = orthographicView(s.volume->geometry(), StandardView::Anterior);
    const glm::dvec3 centre = s.volume->geometry().indexToPhysical(centreIndex);
    s.expected = [centre, radius, a](const Ray &ray) {
        Expected e;
        const double d = distanceToRay(ray, centre);
        if (d > 0.85 * radius && d < radius + 0.5)
            return e; // near the silhouette the chord changes faster than a sample can resolve
        e.checked = true;
        const double chord = d < radius ? 2.0 * std::sqrt(radius * radius - d * d) : 0.0;
        e.rgb = glm::dvec3(kColour) * pathOpacity(a, chord, 1.0) * 255.0;
        const double sampling
            = chord > 0.0 ? pathOpacity(a, chord + 2 * kStep, 1.0) - pathOpacity(a, chord - 2 * kStep, 1.0) : 0.0;
        e.tolerance = kRoundingLevels + 255.0 * sampling;
        return e;
    };
    return s;
}

// The isosurface of the same sphere: a disc of the TF's colour at the iso value, background outside.
Scene sphereIso()
{
    const glm::dvec3 centreIndex(20.4, 19.2, 18.7);
    const double radius = 12.5;
    Scene s;
    s.volume = sphereVolume(centreIndex, radius);
    s.tf.setPoints({ { -3000.0, kColour, 1.0 }, { 3000.0, kColour, 1.0 } });
    s.settings.blendMode = BlendMode::Isosurface;
    s.settings.isoValue = 0.0;
    s.settings.sampleDistance = kStep;
    s.camera = orthographicView(s.volume->geometry(), StandardView::Left);
    const glm::dvec3 centre = s.volume->geometry().indexToPhysical(centreIndex);
    s.expected = [centre, radius](const Ray &ray) {
        Expected e;
        const double d = distanceToRay(ray, centre);
        if (std::abs(d - radius) < 0.5)
            return e; // the rim: a ray that grazes the sphere may cross between two samples unseen
        e.checked = true;
        e.rgb = d < radius ? glm::dvec3(kColour) * 255.0 : glm::dvec3(0.0);
        return e;
    };
    return s;
}

// Maximum intensity of v = 3i + 2j + 4k seen along +y (anterior): the maximum along each ray is at the last
// voxel centre, j = ny - 1, and a grey ramp over [0, max] shows it as v / max.
Scene rampMip()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(16, 20, 24);
    g.origin = glm::dvec3(-4.0, 8.0, -20.0);
    Scene s;
    s.volume = Volume::create(g, VoxelType::UInt8);
    auto ramp = [](const glm::dvec3 &idx) { return 3.0 * idx.x + 2.0 * idx.y + 4.0 * idx.z; };
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i)
                s.volume->setValue(i, j, k, ramp(glm::dvec3(i, j, k)));
    s.volume->markModified();
    const double top = ramp(glm::dvec3(g.dims - 1));
    s.tf.setPoints({ { 0.0, glm::vec3(0.0f), 1.0 }, { top, glm::vec3(1.0f), 1.0 } });
    s.settings.blendMode = BlendMode::Maximum;
    s.settings.sampleDistance = kStep;
    s.glFilterLevels = 255.0 / top; // one uint8 step of the value, shown on a grey ramp over [0, top]
    s.camera = orthographicView(g, StandardView::Anterior);
    s.expected = [g, ramp, top](const Ray &ray) {
        Expected e;
        glm::dvec3 idx = g.physicalToIndex(ray.origin);
        if (idx.x < 0.5 || idx.x > g.dims.x - 1.5 || idx.z < 0.5 || idx.z > g.dims.z - 1.5)
            return e; // outside the voxel centres the texture clamps: not the ramp any more
        e.checked = true;
        idx.y = g.dims.y - 1;
        e.rgb = glm::dvec3(255.0 * ramp(idx) / top);
        return e;
    };
    return s;
}

Scene sceneNamed(const QString &name)
{
    if (name == u"slab-x")
        return constantSlab(StandardView::Left);
    if (name == u"slab-y")
        return constantSlab(StandardView::Anterior);
    if (name == u"slab-z")
        return constantSlab(StandardView::Superior);
    if (name == u"sphere-chord")
        return sphereChord();
    if (name == u"sphere-iso")
        return sphereIso();
    return rampMip();
}

} // namespace

class TestRaycastAnalytic : public QObject
{
    Q_OBJECT

private:
    OffscreenRenderer m_gl;
    QString m_glError;

private Q_SLOTS:
    void initTestCase()
    {
        if (!m_gl.create(QSize(kSize, kSize), &m_glError) && m_glError.isEmpty())
            m_glError = QStringLiteral("unknown reason");
    }

    void closedForm_data()
    {
        QTest::addColumn<QString>("scene");
        QTest::addColumn<bool>("gl");
        for (const char *scene : { "slab-x", "slab-y", "slab-z", "sphere-chord", "sphere-iso", "ramp-mip" })
            for (const bool gl : { false, true })
                QTest::addRow("%s %s", scene, gl ? "gl" : "cpu") << QString::fromLatin1(scene) << gl;
    }

    void closedForm()
    {
        QFETCH(QString, scene);
        QFETCH(bool, gl);
        if (gl && !m_gl.isValid())
            QSKIP(qPrintable(QStringLiteral("no OpenGL 3.3 core context: %1").arg(m_glError)));
        const Scene s = sceneNamed(scene);
        QImage image;
        if (gl) {
            m_gl.renderer().setVolume(s.volume);
            m_gl.renderer().setTransferFunction(s.tf);
            m_gl.renderer().setDisplacementField(nullptr);
            QString error;
            QVERIFY2(m_gl.draw(s.camera, s.settings, &error), qPrintable(error));
            image = m_gl.image();
        } else {
            image = toQImage(CpuRayCaster(s.volume, s.tf, s.settings).render(s.camera, kSize, kSize));
        }
        QCOMPARE(image.size(), QSize(kSize, kSize));
        int checked = 0;
        double worstExcess = -1e30;
        QString worst;
        for (int y = 0; y < kSize; ++y)
            for (int x = 0; x < kSize; ++x) {
                Expected e = s.expected(pixelRay(s.camera, x, y));
                if (!e.checked)
                    continue;
                if (gl)
                    e.tolerance += s.glFilterLevels;
                ++checked;
                const QRgb p = image.pixel(x, y);
                const glm::dvec3 got(qRed(p), qGreen(p), qBlue(p));
                const double err
                    = std::max({ std::abs(got.r - e.rgb.r), std::abs(got.g - e.rgb.g), std::abs(got.b - e.rgb.b) });
                if (err - e.tolerance > worstExcess) {
                    worstExcess = err - e.tolerance;
                    worst = QStringLiteral("pixel (%1, %2): (%3, %4, %5), expected (%6, %7, %8) within %9")
                                .arg(x)
                                .arg(y)
                                .arg(got.r)
                                .arg(got.g)
                                .arg(got.b)
                                .arg(e.rgb.r, 0, 'f', 1)
                                .arg(e.rgb.g, 0, 'f', 1)
                                .arg(e.rgb.b, 0, 'f', 1)
                                .arg(e.tolerance, 0, 'f', 2);
                }
            }
        QVERIFY2(checked > kSize * kSize / 8, qPrintable(QStringLiteral("only %1 pixels checked").arg(checked)));
        qInfo().noquote() << scene << (gl ? "gl" : "cpu") << checked << "pixels; closest to its tolerance:" << worst;
        QVERIFY2(worstExcess <= 0.0, qPrintable(worst));
    }
};

QTEST_MAIN(TestRaycastAnalytic)
#include "tst_raycastanalytic.moc"
