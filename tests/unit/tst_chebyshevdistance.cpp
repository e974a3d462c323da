// SPDX-License-Identifier: MIT
// core/raycast/chebyshevdistance.h: the two-pass chessboard distance against brute force, on the grids the
// renderer marches (bricks for empty-space skipping, deformation cells for the deformed span of a ray).
#include "core/raycast/chebyshevdistance.h"

#include <QtTest>

#include <algorithm>
#include <cstdlib>
#include <random>

using namespace palpate;

class TestChebyshevDistance : public QObject
{
    Q_OBJECT

private:
    static std::vector<std::uint8_t> bruteForce(const std::vector<std::uint8_t> &marked, const glm::ivec3 &n)
    {
        std::vector<std::uint8_t> d(marked.size(), 255);
        for (int z = 0; z < n.z; ++z)
            for (int y = 0; y < n.y; ++y)
                for (int x = 0; x < n.x; ++x) {
                    int best = 255;
                    for (int c = 0; c < n.z; ++c)
                        for (int b = 0; b < n.y; ++b)
                            for (int a = 0; a < n.x; ++a)
                                if (marked[std::size_t(a + n.x * (b + n.y * c))])
                                    best = std::min(
                                        best, std::max({ std::abs(a - x), std::abs(b - y), std::abs(c - z) }));
                    d[std::size_t(x + n.x * (y + n.y * z))] = std::uint8_t(best);
                }
        return d;
    }

private Q_SLOTS:
    void matchesBruteForce_data()
    {
        QTest::addColumn<int>("nx");
        QTest::addColumn<int>("ny");
        QTest::addColumn<int>("nz");
        QTest::addColumn<double>("density");
        QTest::newRow("cube, sparse") << 12 << 12 << 12 << 0.002;
        QTest::newRow("cube, dense") << 12 << 12 << 12 << 0.1;
        QTest::newRow("anisotropic") << 17 << 5 << 9 << 0.01;
        QTest::newRow("one slab") << 20 << 20 << 1 << 0.01;
    }

    void matchesBruteForce()
    {
        QFETCH(int, nx);
        QFETCH(int, ny);
        QFETCH(int, nz);
        QFETCH(double, density);
        const glm::ivec3 n(nx, ny, nz);
        std::mt19937 rng(7);
        std::bernoulli_distribution mark(density);
        for (int trial = 0; trial < 20; ++trial) {
            std::vector<std::uint8_t> marked(std::size_t(nx) * ny * nz);
            for (auto &m : marked)
                m = mark(rng) ? 255 : 0;
            QCOMPARE(chebyshevDistance(marked, n), bruteForce(marked, n));
        }
    }

    void nothingMarkedIsFarEverywhere()
    {
        const std::vector<std::uint8_t> d = chebyshevDistance(std::vector<std::uint8_t>(27, 0), glm::ivec3(3));
        QVERIFY(std::all_of(d.begin(), d.end(), [](std::uint8_t v) { return v == 255; }));
    }

    void distanceCapsAt255()
    {
        const glm::ivec3 n(300, 1, 1);
        std::vector<std::uint8_t> marked(300, 0);
        marked[0] = 1;
        const std::vector<std::uint8_t> d = chebyshevDistance(marked, n);
        QCOMPARE(int(d[0]), 0);
        QCOMPARE(int(d[254]), 254);
        QCOMPARE(int(d[299]), 255);
    }
};

QTEST_MAIN(TestChebyshevDistance)
#include "tst_chebyshevdistance.moc"
