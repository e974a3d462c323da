// SPDX-License-Identifier: MIT
// DeformedResample: the region it resamples and the values it gives, against a translation known in closed form.
#include "core/raycast/deformedresample.h"

#include <QtTest>

#include <cmath>

using namespace palpate;

namespace {

// V = x + 3y + 5z at voxel (x, y, z): trilinear interpolation reproduces it exactly anywhere inside.
VolumePtr rampVolume(const glm::ivec3 &dims, VoxelType type)
{
    VolumeGeometry g;
    g.dims = dims;
    g.spacing = glm::dvec3(1.0, 1.5, 2.0);
    VolumePtr v = Volume::create(g, type);
    for (int z = 0; z < dims.z; ++z)
        for (int y = 0; y < dims.y; ++y)
            for (int x = 0; x < dims.x; ++x)
                v->setValue(x, y, z, x + 3 * y + 5 * z);
    v->markModified();
    return v;
}

} // namespace

class TestDeformedResample : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void changedVoxelsCoverTheMarkedBounds()
    {
        const glm::ivec3 n(40, 30, 20);
        // Voxel i's centre is at (i + 0.5) / n: [0.25, 0.5] along x holds the centres of voxels 10..19.
        const VoxelBox b
            = DeformedResample::changedVoxels(glm::vec3(0.25f, 0.0f, -1e30f), glm::vec3(0.5f, 1.0f, 1e30f), n);
        QCOMPARE(b.lo, glm::ivec3(9, 0, 0));
        QCOMPARE(b.hi, glm::ivec3(20, 29, 19));
        QVERIFY(DeformedResample::changedVoxels(glm::vec3(1.0f), glm::vec3(0.0f), n).isEmpty());
    }

    void resampleBoxHoldsEveryBrickWindowThatReadsTheChange()
    {
        const glm::ivec3 n(64, 64, 64), bs(8);
        const VoxelBox changed { glm::ivec3(20, 30, 0), glm::ivec3(25, 40, 63) };
        const VoxelBox box = DeformedResample::resampleBox(changed, n, bs);
        QVERIFY(box.contains(changed.grown(2, n)));
        for (int b = 0; b < 8; ++b) {
            // Brick b reads voxels 8b - 1 .. 8b + 8 along each axis (BrickRanges).
            const int lo = std::max(0, 8 * b - 1), hi = std::min(63, 8 * b + 8);
            for (int a = 0; a < 3; ++a) {
                const bool reads = hi >= changed.lo[a] && lo <= changed.hi[a];
                if (reads)
                    QVERIFY2(box.lo[a] <= lo && hi <= box.hi[a],
                        qPrintable(QStringLiteral("axis %1 brick %2").arg(a).arg(b)));
            }
        }
        QCOMPARE(box.lo, glm::ivec3(15, 23, 0));
        QCOMPARE(box.hi, glm::ivec3(32, 48, 63));
    }

    void translationShiftsTheValues_data()
    {
        QTest::addColumn<int>("type");
        QTest::newRow("float") << int(VoxelType::Float32);
        QTest::newRow("int16") << int(VoxelType::Int16);
    }

    void translationShiftsTheValues()
    {
        // u = t everywhere in the middle of the box: V'(y) = V(y - t), which the ramp gives in closed form.
        QFETCH(int, type);
        const VolumePtr v = rampVolume(glm::ivec3(24, 20, 16), VoxelType(type));
        const VolumeGeometry &g = v->geometry();
        DisplacementField field(glm::ivec3(9, 9, 9), g.boxSizeMm());
        const glm::dvec3 t(1.25, -0.75, 1.5); // mm
        for (int c = 3; c <= 5; ++c)
            for (int b = 3; b <= 5; ++b)
                for (int a = 3; a <= 5; ++a)
                    field.set(field.nodeIndex(a, b, c), glm::vec3(t));
        field.touch();
        const VoxelBox box { glm::ivec3(0), g.dims - 1 };
        const VolumePtr r = DeformedResample::resample(*v, field, box, box, 6);
        QVERIFY(r);
        QCOMPARE(r->dims(), g.dims);
        const glm::dvec3 node = field.nodeSpacingMm();
        int checked = 0;
        for (int z = 0; z < g.dims.z; ++z)
            for (int y = 0; y < g.dims.y; ++y)
                for (int x = 0; x < g.dims.x; ++x) {
                    const glm::dvec3 ymm = (glm::dvec3(x, y, z) + 0.5) * g.spacing;
                    const glm::dvec3 rest = ymm - t;
                    // Where the whole cell around the rest position moves by t (nodes 3..5), V'(y) = V(y - t).
                    if (glm::any(glm::lessThan(rest, 3.0 * node)) || glm::any(glm::greaterThan(rest, 5.0 * node)))
                        continue;
                    const glm::dvec3 i = rest / g.spacing - 0.5;
                    const double expected = i.x + 3.0 * i.y + 5.0 * i.z;
                    const double got = r->value(x, y, z);
                    const double tol = type == int(VoxelType::Float32) ? 1e-3 : 0.5; // integers round to nearest
                    QVERIFY2(std::abs(got - expected) <= tol,
                        qPrintable(
                            QStringLiteral("(%1 %2 %3): %4, expected %5").arg(x).arg(y).arg(z).arg(got).arg(expected)));
                    ++checked;
                }
        QVERIFY(checked > 20);
        // Far from the moving nodes V' = V, copied.
        QCOMPARE(r->value(0, 0, 0), v->value(0, 0, 0));
        QCOMPARE(r->value(23, 19, 15), v->value(23, 19, 15));
    }

    void onlyTheChangedVoxelsAreResampled()
    {
        const VolumePtr v = rampVolume(glm::ivec3(16, 16, 16), VoxelType::Float32);
        DisplacementField field(glm::ivec3(5, 5, 5), v->geometry().boxSizeMm());
        field.set(field.nodeIndex(2, 2, 2), glm::vec3(2.0f, 0.0f, 0.0f));
        field.touch();
        const VoxelBox box { glm::ivec3(2), glm::ivec3(13) };
        const VoxelBox changed { glm::ivec3(4), glm::ivec3(11) };
        const VolumePtr r = DeformedResample::resample(*v, field, box, changed, 6);
        QVERIFY(r);
        QCOMPARE(r->dims(), glm::ivec3(12));
        QCOMPARE(r->value(0, 0, 0), v->value(2, 2, 2)); // outside `changed`: the volume's own voxel
        QVERIFY(r->value(6, 6, 6) < v->value(8, 8, 8) - 0.5); // the centre comes from -x
        QVERIFY(!DeformedResample::resample(*v, field, changed, box, 6)); // `changed` must lie in the box
    }

    void tissueFromOutsideTheBoxIsNotResampled()
    {
        // A face that moves inwards shows rest positions beyond the box, where the deformed ray caster shows
        // nothing and no value can say so: no resampling, the renderer takes the inverse per sample.
        const VolumePtr v = rampVolume(glm::ivec3(16, 16, 16), VoxelType::Float32);
        DisplacementField field(glm::ivec3(5, 5, 5), v->geometry().boxSizeMm());
        for (int c = 0; c < 5; ++c)
            for (int b = 0; b < 5; ++b)
                field.set(field.nodeIndex(4, b, c), glm::vec3(-3.0f, 0.0f, 0.0f));
        field.touch();
        const VoxelBox box { glm::ivec3(0), glm::ivec3(15) };
        QVERIFY(!DeformedResample::resample(*v, field, box, box, 6));
    }
};

QTEST_GUILESS_MAIN(TestDeformedResample)
#include "tst_deformedresample.moc"
