// SPDX-License-Identifier: MIT
// core/raycast/deformedregionfaces.h: the surface the renderer rasterizes to find the pixels whose ray can meet a
// deformed cell. Every ray through a marked block must cross it (else a pixel would show tissue undeformed); a ray
// that misses every block by more than the growth must not (else the split would save nothing).
#include "core/raycast/deformedregionfaces.h"

#include <QtTest>

#include <cmath>
#include <optional>
#include <random>

using namespace palpate;

namespace {

// Where the ray o + t d (t >= 0) crosses triangle abc (Moller-Trumbore), counting its edges as inside.
bool crosses(const glm::dvec3 &o, const glm::dvec3 &d, const glm::dvec3 &a, const glm::dvec3 &b, const glm::dvec3 &c)
{
    const glm::dvec3 e1 = b - a, e2 = c - a;
    const glm::dvec3 p = glm::cross(d, e2);
    const double det = glm::dot(e1, p);
    if (std::abs(det) < 1e-14)
        return false;
    const glm::dvec3 s = o - a;
    const double u = glm::dot(s, p) / det;
    const glm::dvec3 q = glm::cross(s, e1);
    const double v = glm::dot(d, q) / det;
    const double t = glm::dot(e2, q) / det;
    return u >= -1e-9 && v >= -1e-9 && u + v <= 1.0 + 1e-9 && t >= 0.0;
}

bool rayMeetsBox(const glm::dvec3 &o, const glm::dvec3 &d, const glm::dvec3 &lo, const glm::dvec3 &hi)
{
    double t0 = 0.0, t1 = 1e30;
    for (int a = 0; a < 3; ++a) {
        if (std::abs(d[a]) < 1e-15) {
            if (o[a] < lo[a] || o[a] > hi[a])
                return false;
            continue;
        }
        double ta = (lo[a] - o[a]) / d[a], tb = (hi[a] - o[a]) / d[a];
        if (ta > tb)
            std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
    }
    return t0 <= t1;
}

// A displacement that is non-zero only in a ball (so some blocks are marked and most are not), plus, when
// `border`, a patch of moved nodes on the +x face, whose blocks reach out to the ray bounds.
DisplacementField ballField(const glm::ivec3 &nodes, bool border)
{
    DisplacementField f(nodes, glm::dvec3(100.0, 80.0, 90.0));
    for (int c = 0; c < nodes.z; ++c)
        for (int b = 0; b < nodes.y; ++b)
            for (int a = 0; a < nodes.x; ++a) {
                const glm::dvec3 p = f.nodeRestPosition(a, b, c) / f.boxSizeMm();
                const bool inBall = glm::length(p - glm::dvec3(0.4, 0.5, 0.45)) < 0.2;
                const bool onBorder
                    = border && a == nodes.x - 1 && std::abs(p.y - 0.3) < 0.1 && std::abs(p.z - 0.7) < 0.1;
                if (inBall || onBorder)
                    f.set(f.nodeIndex(a, b, c), glm::vec3(1.0f, -0.5f, 0.25f));
            }
    f.touch();
    return f;
}

} // namespace

class TestDeformedRegionFaces : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void nothingMarkedGivesNoFaces()
    {
        const DisplacementField f(glm::ivec3(10), glm::dvec3(50.0));
        const DeformedCells cells = deformedCells(f);
        QVERIFY(deformedRegionFaces(cells, cells.shaded, glm::vec3(0.0f), glm::vec3(1.0f), 1e-4f).empty());
    }

    void facesEncloseTheMarkedBlocks_data()
    {
        QTest::addColumn<int>("nodes");
        QTest::addColumn<bool>("border");
        QTest::addColumn<bool>("shading");
        QTest::newRow("20 nodes: one cell per block") << 20 << false << false;
        QTest::newRow("20 nodes, shaded marks, a border patch") << 20 << true << true;
        QTest::newRow("70 nodes: three cells per block, a border patch") << 70 << true << false;
    }

    void facesEncloseTheMarkedBlocks()
    {
        QFETCH(int, nodes);
        QFETCH(bool, border);
        QFETCH(bool, shading);
        const DisplacementField f = ballField(glm::ivec3(nodes), border);
        const DeformedCells cells = deformedCells(f);
        const CellMarks &marks = cells.marks(shading);
        QVERIFY(marks.marked > 0);
        const glm::vec3 boundsMin(-0.05f), boundsMax(1.08f);
        const float grow = 1e-3f;
        const std::vector<glm::vec3> tri = deformedRegionFaces(cells, marks, boundsMin, boundsMax, grow);
        QVERIFY(!tri.empty() && tri.size() % 3 == 0);
        // The marked blocks as boxes, reaching the bounds on the grid's border, as the shader sees them.
        std::vector<std::pair<glm::dvec3, glm::dvec3>> blocks;
        const glm::ivec3 mc = cells.marchCount;
        for (int z = 0; z < mc.z; ++z)
            for (int y = 0; y < mc.y; ++y)
                for (int x = 0; x < mc.x; ++x) {
                    const glm::ivec3 j(x, y, z);
                    if (marks.distance[std::size_t(x + mc.x * (y + mc.y * z))] != 0)
                        continue;
                    glm::dvec3 lo = glm::dvec3(j * cells.marchFactor) / glm::dvec3(cells.count);
                    glm::dvec3 hi
                        = glm::dvec3(glm::min((j + 1) * cells.marchFactor, cells.count)) / glm::dvec3(cells.count);
                    for (int a = 0; a < 3; ++a) {
                        if (j[a] == 0)
                            lo[a] = boundsMin[a];
                        if (j[a] == mc[a] - 1)
                            hi[a] = boundsMax[a];
                    }
                    blocks.emplace_back(lo, hi);
                }
        QCOMPARE(std::int64_t(blocks.size()) > 0, true);
        std::mt19937 rng(7);
        std::uniform_real_distribution<double> eye(-1.5, 2.5), target(0.1, 0.9), in(0.0, 1.0);
        int meets = 0, misses = 0;
        for (int i = 0; i < 4000; ++i) {
            // Eyes all around the box, some inside the deformed ball; rays towards points in the box.
            glm::dvec3 o(eye(rng), eye(rng), eye(rng));
            if (i % 5 == 0)
                o = glm::dvec3(0.4, 0.5, 0.45) + 0.1 * glm::dvec3(in(rng)-0.5, in(rng)-0.5, in(rng)-0.5);
            const glm::dvec3 d = glm::normalize(glm::dvec3(target(rng), target(rng), target(rng)) - o);
            bool meetsBlock = false, nearBlock = false;
            for (const auto &[lo, hi] : blocks) {
                meetsBlock = meetsBlock || rayMeetsBox(o, d, lo, hi);
                nearBlock = nearBlock || rayMeetsBox(o, d, lo - 2.0 * grow, hi + 2.0 * grow);
            }
            bool hitsFace = false;
            for (std::size_t t = 0; t < tri.size() && !hitsFace; t += 3)
                hitsFace = crosses(o, d, tri[t], tri[t + 1], tri[t + 2]);
            if (meetsBlock) {
                ++meets;
                QVERIFY2(
                    hitsFace, qPrintable(QStringLiteral("ray %1 meets a marked block but crosses no face").arg(i)));
            } else if (!nearBlock) {
                ++misses;
                QVERIFY2(!hitsFace, qPrintable(QStringLiteral("ray %1 misses every block but crosses a face").arg(i)));
            }
        }
        qInfo("%zu triangles; %d rays meet the marked blocks, %d miss them", tri.size() / 3, meets, misses);
        QVERIFY(meets > 400 && misses > 400);
    }
};

QTEST_GUILESS_MAIN(TestDeformedRegionFaces)
#include "tst_deformedregionfaces.moc"
