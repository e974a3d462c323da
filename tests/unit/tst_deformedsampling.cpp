// SPDX-License-Identifier: MIT
// core/raycast/deformedsampling.h: the shading correction C = J^-T - I and the cells where samples can move.
#include "core/raycast/deformedsampling.h"

#include <QtTest>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <random>

using namespace palpate;

class TestDeformedSampling : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void affineFieldGivesExactCorrection()
    {
        // u(X) = A X: J = I + A everywhere, so C = (I + A)^-T - I at every node, borders included.
        DisplacementField f(glm::ivec3(6, 5, 7), glm::dvec3(50.0, 40.0, 60.0));
        const glm::dmat3 a(0.10, -0.05, 0.02, 0.03, 0.08, -0.04, -0.02, 0.06, 0.12); // columns
        for (int c = 0; c < 7; ++c)
            for (int b = 0; b < 5; ++b)
                for (int x = 0; x < 6; ++x)
                    f.set(f.nodeIndex(x, b, c), glm::vec3(a * f.nodeRestPosition(x, b, c)));
        f.touch();
        const glm::dmat3 expected = glm::inverse(glm::transpose(glm::dmat3(1.0) + a)) - glm::dmat3(1.0);
        const std::vector<glm::mat3> corr = gradientCorrections(f);
        for (const glm::mat3 &m : corr)
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j)
                    QVERIFY2(std::abs(double(m[i][j]) - expected[i][j]) < 1e-5, qPrintable(QString::number(m[i][j])));
        const glm::mat3 s = sampleGradientCorrection(f, corr, glm::dvec3(17.0, 23.0, 31.0));
        QVERIFY(std::abs(double(s[1][2]) - expected[1][2]) < 1e-5);
    }

    void correctedGradientMatchesDeformedDifferences()
    {
        // V(X) = dot(k, X): V'(y) = V(phi^-1(y)); its finite differences must match g + C g with g = k.
        DisplacementField f(glm::ivec3(17), glm::dvec3(64.0));
        const glm::dvec3 centre(32.0);
        for (int c = 0; c < 17; ++c)
            for (int b = 0; b < 17; ++b)
                for (int a = 0; a < 17; ++a) {
                    const glm::dvec3 p = f.nodeRestPosition(a, b, c) - centre;
                    const double w = std::exp(-glm::dot(p, p) / (2.0 * 12.0 * 12.0));
                    f.set(f.nodeIndex(a, b, c), glm::vec3(glm::dvec3(5.0, 2.0, -3.0) * w));
                }
        f.touch();
        const std::vector<glm::mat3> corr = gradientCorrections(f);
        const glm::dvec3 k(0.3, -0.7, 0.5);
        auto deformedValue = [&](const glm::dvec3 &y) { return glm::dot(k, f.inverse(y, 30)); };
        double worst = 0.0;
        for (const glm::dvec3 &y :
            { glm::dvec3(30.0, 33.0, 29.0), glm::dvec3(40.0, 28.0, 35.0), glm::dvec3(25.0, 37.0, 31.0) }) {
            glm::dvec3 fd;
            for (int i = 0; i < 3; ++i) {
                glm::dvec3 d(0.0);
                d[i] = 0.05;
                fd[i] = (deformedValue(y + d) - deformedValue(y - d)) / 0.1;
            }
            const glm::dvec3 x = f.inverse(y, 30);
            const glm::dvec3 g = k + glm::dvec3(sampleGradientCorrection(f, corr, x) * glm::vec3(k));
            worst = std::max(worst, glm::length(g - fd) / glm::length(fd));
            QVERIFY2(glm::length(k - fd) / glm::length(fd) > 0.05,
                "the field does not bend the gradient: the test shows nothing");
        }
        // Node-wise central differences, interpolated: a few per cent from the exact derivative on 4 mm cells.
        QVERIFY2(worst < 0.08, qPrintable(QString::number(worst)));
        qInfo() << "corrected gradient vs deformed finite differences: worst relative error" << worst;
    }

    void unmarkedCellsAreExactlyUndeformed()
    {
        DisplacementField f(glm::ivec3(20, 18, 16), glm::dvec3(100.0, 90.0, 80.0));
        for (int c = 7; c <= 9; ++c)
            for (int b = 8; b <= 9; ++b)
                for (int a = 3; a <= 5; ++a)
                    f.set(f.nodeIndex(a, b, c), glm::vec3(1.0f, -2.0f, 0.5f));
        f.touch();
        const DeformedCells d = deformedCells(f);
        QCOMPARE(d.count, glm::ivec3(19, 17, 15));
        const std::vector<glm::mat3> corr = gradientCorrections(f);
        for (bool shading : { false, true }) {
            const CellMarks &m = d.marks(shading);
            QVERIFY(m.marked > 0 && m.markedFraction() < 0.2);
            std::mt19937 rng(7);
            std::uniform_real_distribution<double> uni(-0.05, 1.05); // a little outside the box too: the field clamps
            int unmarked = 0;
            for (int i = 0; i < 20000; ++i) {
                const glm::dvec3 t(uni(rng), uni(rng), uni(rng));
                const glm::ivec3 cell
                    = glm::clamp(glm::ivec3(glm::floor(t * glm::dvec3(d.count))), glm::ivec3(0), d.count - 1);
                const bool inBox = glm::all(glm::greaterThanEqual(glm::vec3(t), m.boxMin))
                    && glm::all(glm::lessThanEqual(glm::vec3(t), m.boxMax));
                const bool marked = m.mask[std::size_t(d.index(cell.x, cell.y, cell.z))] != 0;
                const glm::dvec3 mm = t * f.boxSizeMm();
                if (marked) {
                    QVERIFY(inBox);
                    continue;
                }
                ++unmarked;
                // What the renderers read there: u, the inverse (start and iterations) and, shaded, C.
                QCOMPARE(f.sample(mm), glm::dvec3(0.0));
                QCOMPARE(f.inverse(mm, 3), mm);
                if (shading)
                    QCOMPARE(sampleGradientCorrection(f, corr, mm), glm::mat3(0.0f));
            }
            QVERIFY(unmarked > 10000);
            // A moving node's own cells are marked; shading also marks the cells next to them.
            QVERIFY(m.mask[std::size_t(d.index(4, 8, 8))] != 0);
            QVERIFY(m.mask[std::size_t(d.index(15, 2, 2))] == 0);
            QCOMPARE(m.mask[std::size_t(d.index(1, 8, 8))] != 0, shading);
            QVERIFY(m.mask[std::size_t(d.index(0, 8, 8))] == 0);
        }
        QVERIFY(d.unshaded.marked < d.shaded.marked);
    }

    void marchDistanceIsSafeAndExactWhereMarched_data()
    {
        QTest::addColumn<int>("nodes");
        QTest::newRow("20 nodes: one cell per block") << 20;
        QTest::newRow("70 nodes: blocks of three cells") << 70;
    }

    void marchDistanceIsSafeAndExactWhereMarched()
    {
        // What the shader's march relies on: a block at distance d has no block with a marked cell within
        // d - 1 (so a ray may leave that cube in one step), and within the marked bounds, where it marches, d is
        // exact (so it leaves as much as it can).
        QFETCH(int, nodes);
        DisplacementField f(glm::ivec3(nodes), glm::dvec3(100.0));
        const int a0 = nodes / 4, b0 = nodes / 3;
        f.set(f.nodeIndex(a0, b0, nodes / 2), glm::vec3(1.0f, 0.0f, 0.0f));
        f.set(f.nodeIndex(a0 + nodes / 3, b0, nodes / 2 + 2), glm::vec3(0.0f, 2.0f, 0.0f));
        f.touch();
        const DeformedCells d = deformedCells(f);
        for (bool shading : { false, true }) {
            const CellMarks &m = d.marks(shading);
            const glm::ivec3 n = d.marchCount;
            QCOMPARE(n, DeformedCells::marchCountFor(d.count));
            QVERIFY(glm::all(glm::lessThanEqual(n, glm::ivec3(DeformedCells::marchCells))));
            std::vector<glm::ivec3> markedBlocks;
            for (int z = 0; z < d.count.z; ++z)
                for (int y = 0; y < d.count.y; ++y)
                    for (int x = 0; x < d.count.x; ++x)
                        if (m.mask[std::size_t(d.index(x, y, z))])
                            markedBlocks.push_back(glm::ivec3(x, y, z) / d.marchFactor);
            QVERIFY(!markedBlocks.empty());
            glm::ivec3 lo(n), hi(-1);
            for (const glm::ivec3 &b : markedBlocks) {
                lo = glm::min(lo, b);
                hi = glm::max(hi, b);
            }
            for (int z = 0; z < n.z; ++z)
                for (int y = 0; y < n.y; ++y)
                    for (int x = 0; x < n.x; ++x) {
                        int nearest = 255;
                        for (const glm::ivec3 &b : markedBlocks)
                            nearest = std::min(
                                nearest, std::max({ std::abs(b.x - x), std::abs(b.y - y), std::abs(b.z - z) }));
                        const int stored = m.distance[std::size_t(x + n.x * (y + n.y * z))];
                        QVERIFY2(stored <= nearest, "a march step would pass a deformed block");
                        const bool within = glm::all(glm::greaterThanEqual(glm::ivec3(x, y, z), lo))
                            && glm::all(glm::lessThanEqual(glm::ivec3(x, y, z), hi));
                        if (within)
                            QCOMPARE(stored, nearest);
                    }
        }
    }

    void zeroFieldMarksNothing()
    {
        const DeformedCells d = deformedCells(DisplacementField(glm::ivec3(8), glm::dvec3(10.0)));
        for (const CellMarks *m : { &d.unshaded, &d.shaded }) {
            QCOMPARE(m->marked, std::int64_t(0));
            QVERIFY(m->boxMin.x > m->boxMax.x);
            QVERIFY(std::all_of(m->distance.begin(), m->distance.end(), [](std::uint8_t v) { return v == 255; }));
        }
    }
};

QTEST_MAIN(TestDeformedSampling)
#include "tst_deformedsampling.moc"
