// SPDX-License-Identifier: MIT
// Empty-space skipping under deformation (core/raycast/deformedoccupancy.h) must never drop a sample that shows
// something: at random points y of every brick the deformed classification calls empty, the volume read where the
// renderers read it (the k-iteration inverse, DisplacementField::inverse) is fully transparent. And it stays tight
// where the field is zero: those bricks keep their rest classification. The projections' gathered ranges hold every
// value a deformed brick's samples read.
#include "core/deform/deformationengine.h"
#include "core/raycast/brickranges.h"
#include "core/raycast/deformedoccupancy.h"
#include "core/raycast/tftable.h"

#include <QtTest>

#include <random>

using namespace palpate;

namespace {

VolumePtr blobs()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(48, 44, 40);
    g.spacing = glm::dvec3(1.0, 1.2, 0.9);
    VolumePtr v = Volume::create(g, VoxelType::UInt8);
    const glm::dvec3 box = g.boxSizeMm();
    const glm::dvec3 a = 0.45 * box, b = glm::dvec3(0.75, 0.3, 0.6) * box;
    for (int k = 0; k < g.dims.z; ++k)
        for (int j = 0; j < g.dims.y; ++j)
            for (int i = 0; i < g.dims.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) * g.spacing;
                const bool in = glm::length(p - a) < 7.0 || glm::length(p - b) < 4.0;
                v->setValue(i, j, k, in ? 200 : 10);
            }
    v->markModified();
    return v;
}

} // namespace

class TestDeformedOccupancy : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void neverHidesVisibleTissue_data()
    {
        QTest::addColumn<int>("kind");
        QTest::addColumn<int>("iterations");
        QTest::newRow("grab along x, k = 3") << 0 << 3;
        QTest::newRow("diagonal grabs + push, k = 3") << 1 << 3;
        QTest::newRow("diagonal grabs + push, k = 1") << 1 << 1;
        QTest::newRow("diagonal grabs + push, k = 6") << 1 << 6;
    }

    void neverHidesVisibleTissue()
    {
        QFETCH(int, kind);
        QFETCH(int, iterations);
        const VolumePtr volume = blobs();
        const VolumeGeometry &g = volume->geometry();
        const glm::dvec3 box = g.boxSizeMm();
        TransferFunction tf;
        tf.setPoints({ { 0.0, glm::vec3(0.0f), 0.0 }, { 100.0, glm::vec3(0.0f), 0.0 }, { 150.0, glm::vec3(1.0f), 0.6 },
            { 255.0, glm::vec3(1.0f), 0.9 } });
        const TfTable table = bakeTfTable(tf, 0.0, 255.0, 256, 0.5);
        // Small bricks, so that getting the reach wrong by a few millimetres shows.
        const BrickRanges ranges = BrickRanges::compute(*volume, glm::ivec3(2));
        const std::vector<std::uint8_t> rest = ranges.classify(table, glm::ivec3(0));

        DeformationEngine e(g, 20);
        if (kind == 0) {
            e.grab(0.45 * box, 10.0, glm::dvec3(8.0, 0.0, 0.0)); // carries the whole ball 8 mm along +x
        } else {
            e.grab(0.45 * box, 10.0, glm::dvec3(6.0, -4.0, 3.0));
            e.grab(glm::dvec3(0.75, 0.3, 0.6) * box, 4.0, glm::dvec3(-2.0, 3.0, -2.0));
            e.push(glm::dvec3(0.5, 0.62, 0.5) * box, 4.0);
        }
        const DisplacementField &field = e.field();
        QVERIFY(!field.isZero());
        const glm::dvec3 brickMm = glm::dvec3(ranges.brickSize) * g.spacing;
        const double outside = double(field.maxMagnitude()) + g.minSpacing();
        const std::vector<ReachBox> reach = brickReach(field, ranges, brickMm, iterations, outside);
        const std::vector<std::uint8_t> occ = gatherOccupancy(ranges, rest, reach, brickMm, 0.5 * g.spacing, outside);
        QCOMPARE(occ.size(), rest.size());

        std::mt19937 rng(11);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        int checked = 0;
        int emptyBricks = 0;
        for (int b = 0; b < int(occ.size()); ++b)
            emptyBricks += occ[std::size_t(b)] == 0;
        for (int i = 0; i < 200000; ++i) {
            const glm::dvec3 y = glm::dvec3(unit(rng), unit(rng), unit(rng)) * box;
            const glm::ivec3 bi = glm::clamp(glm::ivec3(glm::floor(y / brickMm)), glm::ivec3(0), ranges.count - 1);
            if (occ[std::size_t(ranges.index(bi.x, bi.y, bi.z))])
                continue;
            const glm::dvec3 x = field.inverse(y, iterations);
            if (glm::any(glm::lessThan(x, glm::dvec3(0.0))) || glm::any(glm::greaterThan(x, box)))
                continue; // outside the box the renderers take nothing
            const double value = volume->sampleLinear(x / g.spacing - 0.5);
            const float alpha = table.lookup(table.coordinate(value)).a;
            if (alpha > 0.0f)
                QFAIL(qPrintable(
                    QStringLiteral("brick (%1,%2,%3) called empty, but y = (%4, %5, %6) shows value %7 (alpha %8)")
                        .arg(bi.x)
                        .arg(bi.y)
                        .arg(bi.z)
                        .arg(y.x)
                        .arg(y.y)
                        .arg(y.z)
                        .arg(value)
                        .arg(alpha)));
            ++checked;
        }
        int restEmpty = 0;
        for (std::uint8_t r : rest)
            restEmpty += r == 0;
        qInfo("%d samples in empty bricks checked; empty bricks %d deformed vs %d at rest of %d", checked, emptyBricks,
            restEmpty, int(rest.size()));
        QVERIFY(checked > 10000);
        QVERIFY2(emptyBricks > int(rest.size()) / 2, "the deformed classification stays tight");
    }

    void zeroFieldKeepsTheRestClassification()
    {
        const VolumePtr volume = blobs();
        const VolumeGeometry &g = volume->geometry();
        TransferFunction tf;
        tf.setPoints(
            { { 0.0, glm::vec3(0.0f), 0.0 }, { 100.0, glm::vec3(0.0f), 0.0 }, { 150.0, glm::vec3(1.0f), 0.6 } });
        const TfTable table = bakeTfTable(tf, 0.0, 255.0, 256, 0.5);
        const BrickRanges ranges = BrickRanges::compute(*volume, glm::ivec3(4));
        const std::vector<std::uint8_t> rest = ranges.classify(table, glm::ivec3(0));
        const DisplacementField zero(glm::ivec3(12), g.boxSizeMm());
        const glm::dvec3 brickMm = glm::dvec3(ranges.brickSize) * g.spacing;
        const std::vector<ReachBox> reach = brickReach(zero, ranges, brickMm, 3, g.minSpacing());
        for (const ReachBox &r : reach)
            QVERIFY(r.isZero());
        QCOMPARE(gatherOccupancy(ranges, rest, reach, brickMm, 0.5 * g.spacing, g.minSpacing()), rest);
    }

    // The projections' bounds (gatherRanges): every value a sample of a deformed brick reads lies in its range.
    void gatheredRangesHoldEverySample_data()
    {
        QTest::addColumn<int>("kind");
        QTest::newRow("grab along x") << 0;
        QTest::newRow("diagonal grabs + push") << 1;
        QTest::newRow("zero field") << 2;
    }

    void gatheredRangesHoldEverySample()
    {
        QFETCH(int, kind);
        const int iterations = 3;
        const VolumePtr volume = blobs();
        const VolumeGeometry &g = volume->geometry();
        const glm::dvec3 box = g.boxSizeMm();
        const BrickRanges ranges = BrickRanges::compute(*volume, glm::ivec3(2));
        DeformationEngine e(g, 20);
        if (kind == 0) {
            e.grab(0.45 * box, 10.0, glm::dvec3(8.0, 0.0, 0.0));
        } else if (kind == 1) {
            e.grab(0.45 * box, 10.0, glm::dvec3(6.0, -4.0, 3.0));
            e.grab(glm::dvec3(0.75, 0.3, 0.6) * box, 4.0, glm::dvec3(-2.0, 3.0, -2.0));
            e.push(glm::dvec3(0.5, 0.62, 0.5) * box, 4.0);
        }
        const DisplacementField &field = e.field();
        const glm::dvec3 brickMm = glm::dvec3(ranges.brickSize) * g.spacing;
        const double outside = double(field.maxMagnitude()) + g.minSpacing();
        const std::vector<ReachBox> reach = brickReach(field, ranges, brickMm, iterations, outside);
        std::vector<float> lo, hi;
        gatherRanges(ranges, reach, brickMm, 0.5 * g.spacing, outside, lo, hi);
        if (kind == 2) {
            QVERIFY(lo == ranges.lo && hi == ranges.hi);
            return;
        }
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        int checked = 0, widened = 0;
        for (std::size_t i = 0; i < lo.size(); ++i)
            widened += lo[i] < ranges.lo[i] || hi[i] > ranges.hi[i];
        for (int i = 0; i < 200000; ++i) {
            const glm::dvec3 y = glm::dvec3(unit(rng), unit(rng), unit(rng)) * box;
            const glm::ivec3 bi = glm::clamp(glm::ivec3(glm::floor(y / brickMm)), glm::ivec3(0), ranges.count - 1);
            const std::size_t b = std::size_t(ranges.index(bi.x, bi.y, bi.z));
            const glm::dvec3 x = field.inverse(y, iterations);
            if (glm::any(glm::lessThan(x, glm::dvec3(0.0))) || glm::any(glm::greaterThan(x, box)))
                continue; // outside the box the renderers use nothing
            const double value = volume->sampleLinear(x / g.spacing - 0.5);
            if (value < double(lo[b]) - 1e-9 || value > double(hi[b]) + 1e-9)
                QFAIL(qPrintable(QStringLiteral("brick (%1,%2,%3) has range [%4, %5], but y = (%6, %7, %8) reads %9")
                                     .arg(bi.x)
                                     .arg(bi.y)
                                     .arg(bi.z)
                                     .arg(lo[b])
                                     .arg(hi[b])
                                     .arg(y.x)
                                     .arg(y.y)
                                     .arg(y.z)
                                     .arg(value)));
            ++checked;
        }
        qInfo("%d samples checked; %d of %d bricks widened by the deformation", checked, widened, int(lo.size()));
        QVERIFY(checked > 100000);
        QVERIFY(widened > 0 && widened < int(lo.size()) / 4);
    }

    // classifyRanges: MIP drops a brick only when nothing at or below its maximum is opaque, MinIP the mirror,
    // the average nothing.
    void projectionsClassifyByOneEnd()
    {
        TransferFunction tf;
        tf.setPoints({ { 0.0, glm::vec3(0.0f), 0.0 }, { 100.0, glm::vec3(0.0f), 0.0 }, { 150.0, glm::vec3(1.0f), 0.6 },
            { 200.0, glm::vec3(1.0f), 0.0 }, { 255.0, glm::vec3(1.0f), 0.0 } });
        const TfTable table = bakeTfTable(tf, 0.0, 255.0, 256, 1.0);
        const std::vector<float> lo { 10.0f, 10.0f, 160.0f, 210.0f, 90.0f };
        const std::vector<float> hi { 90.0f, 160.0f, 240.0f, 250.0f, 99.0f };
        using V = std::vector<std::uint8_t>;
        QCOMPARE(classifyRanges(table, lo, hi, BlendMode::Maximum), (V { 0, 255, 255, 255, 0 }));
        QCOMPARE(classifyRanges(table, lo, hi, BlendMode::Minimum), (V { 255, 255, 255, 0, 255 }));
        QCOMPARE(classifyRanges(table, lo, hi, BlendMode::Composite), (V { 0, 255, 255, 0, 0 }));
        QCOMPARE(classifyRanges(table, lo, hi, BlendMode::Average), (V(5, 255)));
    }
};

QTEST_GUILESS_MAIN(TestDeformedOccupancy)
#include "tst_deformedoccupancy.moc"
