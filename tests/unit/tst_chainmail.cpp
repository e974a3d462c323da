// SPDX-License-Identifier: MIT
// ChainMail invariants: link limits after every operation, locality, rigid regions, resolution independence,
// the inverse's accuracy and bit-exact undo.
#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/stiffnesspresets.h"
#include "core/raycast/rendersettings.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace palpate;

namespace {

VolumeGeometry cube(int n, double spacing)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(n);
    g.spacing = glm::dvec3(spacing);
    return g;
}

constexpr double linkTolMm = 1e-4;

} // namespace

class TestChainMail : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void nodeCounts()
    {
        VolumeGeometry g;
        g.dims = glm::ivec3(256, 256, 100);
        g.spacing = glm::dvec3(0.5, 0.5, 2.0); // box 128 x 128 x 200 mm
        const glm::ivec3 n = DeformationGrid::nodeCountsFor(g, 32);
        QCOMPARE(n.z, 32);
        const DisplacementField f(n, g.boxSizeMm());
        const glm::dvec3 h = f.nodeSpacingMm();
        QVERIFY(std::abs(h.x / h.z - 1.0) < 0.05);
        QCOMPARE(DeformationGrid::nodeCountsFor(cube(8, 1.0), 500), glm::ivec3(128));
        QCOMPARE(DeformationGrid::nodeCountsFor(cube(8, 1.0), 1), glm::ivec3(4));
    }

    void coordinateFrames()
    {
        VolumeGeometry g = cube(10, 2.0);
        g.origin = glm::dvec3(-5.0, 3.0, 7.0);
        g.direction = glm::dmat3(glm::dvec3(0, 1, 0), glm::dvec3(-1, 0, 0), glm::dvec3(0, 0, 1));
        // Voxel 0's centre is half a voxel into the box, at the volume origin in LPS.
        const glm::dvec3 b0 = DeformationGrid::boxMmFromIndex(g, glm::dvec3(0.0));
        QCOMPARE(b0, glm::dvec3(1.0));
        QVERIFY(glm::length(DeformationGrid::lpsFromBoxMm(g, b0) - g.origin) < 1e-12);
        const glm::dvec3 idx(3.0, 4.5, 7.25);
        const glm::dvec3 viaBox = DeformationGrid::lpsFromBoxMm(g, DeformationGrid::boxMmFromIndex(g, idx));
        QVERIFY(glm::length(viaBox - g.indexToPhysical(idx)) < 1e-12);
        QVERIFY(
            glm::length(DeformationGrid::boxMmFromLps(g, viaBox) - DeformationGrid::boxMmFromIndex(g, idx)) < 1e-12);
    }

    void constraintsHoldAfterEveryOperation_data()
    {
        QTest::addColumn<bool>("inhomogeneous");
        QTest::addColumn<bool>("pinBorder");
        QTest::addColumn<int>("relax");
        QTest::newRow("uniform") << false << false << 0;
        QTest::newRow("stiffness") << true << false << 0;
        QTest::newRow("pinned") << true << true << 0;
        QTest::newRow("relaxed") << true << false << 4;
    }
    void constraintsHoldAfterEveryOperation()
    {
        QFETCH(bool, inhomogeneous);
        QFETCH(bool, pinBorder);
        QFETCH(int, relax);
        const VolumeGeometry g = cube(40, 1.5); // 60 mm box
        ChainMailParams p;
        p.pinBorder = pinBorder;
        p.relaxIterations = relax;
        DeformationEngine e(g, 20, p);
        std::mt19937 rng(7);
        if (inhomogeneous) {
            // Random HU between soft tissue and bone, so neighbouring nodes differ wildly in stiffness.
            QString err;
            VolumePtr v = Volume::create(g, VoxelType::Int16, &err);
            QVERIFY2(v, qPrintable(err));
            std::uniform_int_distribution<int> hu(-200, 600);
            for (int k = 0; k < 40; ++k)
                for (int j = 0; j < 40; ++j)
                    for (int i = 0; i < 40; ++i)
                        v->setValue(i, j, k, hu(rng));
            TransferFunction tf;
            tf.setStiffnessCurve(stiffness::ctBoneRigid());
            e.setMaterialSource(v, tf);
        }
        std::uniform_real_distribution<double> pos(5.0, 55.0), drag(-8.0, 8.0), rad(3.0, 12.0);
        for (int op = 0; op < 12; ++op) {
            const glm::dvec3 pt(pos(rng), pos(rng), pos(rng));
            const DeformationDelta d = (op % 3 == 2)
                ? e.push(pt, rad(rng))
                : e.grab(pt, rad(rng), glm::dvec3(drag(rng), drag(rng), drag(rng)));
            const double worst = e.maxConstraintViolationMm();
            QVERIFY2(
                worst <= linkTolMm, qPrintable(QStringLiteral("op %1: link exceeded by %2 mm").arg(op).arg(worst)));
            for (const NodeDelta &nd : d.nodes) {
                QVERIFY(!pinBorder || !e.isPinned(nd.node));
                const glm::ivec3 n = e.nodes();
                const glm::ivec3 c(int(nd.node % n.x), int((nd.node / n.x) % n.y), int(nd.node / (n.x * n.y)));
                QVERIFY(glm::all(glm::greaterThanEqual(c, d.dirtyMin)) && glm::all(glm::lessThanEqual(c, d.dirtyMax)));
            }
        }
        QVERIFY(e.field().maxMagnitude() > (pinBorder ? 0.1f : 1.0f));
        QCOMPARE(e.strokes().size(), 12);
    }

    void nodesOutsideReachDoNotMove()
    {
        const VolumeGeometry g = cube(50, 2.0); // 100 mm box
        ChainMailParams p;
        DeformationEngine e(g, 32, p);
        const glm::dvec3 pt = e.field().nodeRestPosition(15, 15, 15);
        const double r = 8.0;
        const glm::dvec3 dragV(3.0, -1.0, 0.5);
        const DeformationDelta d = e.grab(pt, r, dragV);
        QVERIFY(!d.isEmpty());
        // A node moves only if some grabbed node's target beats the slack along the path to it:
        // |X - pt| < r + |drag_k| / (smallest limit fraction) for some component k.
        const double minFrac = std::min({ p.limits(TissueClass::Soft).compression, p.limits(TissueClass::Soft).stretch,
            p.limits(TissueClass::Soft).shear });
        const double reach = r + std::max({ std::abs(dragV.x), std::abs(dragV.y), std::abs(dragV.z) }) / minFrac + 1e-6;
        const glm::ivec3 n = e.nodes();
        int far = 0;
        for (int c = 0; c < n.z; ++c)
            for (int b = 0; b < n.y; ++b)
                for (int a = 0; a < n.x; ++a) {
                    if (glm::length(e.field().nodeRestPosition(a, b, c) - pt) < reach)
                        continue;
                    ++far;
                    QCOMPARE(e.field().at(e.field().nodeIndex(a, b, c)), glm::vec3(0.0f));
                }
        QVERIFY(far > 1000);
        // And the grabbed material point itself moved by the full drag.
        QVERIFY(glm::length(e.field().sample(pt) - dragV) < 1e-3);
    }

    void rigidRegionMovesRigidly()
    {
        const VolumeGeometry g = cube(60, 1.0);
        QString err;
        VolumePtr v = Volume::create(g, VoxelType::Int16, &err);
        QVERIFY2(v, qPrintable(err));
        for (int k = 0; k < 60; ++k)
            for (int j = 0; j < 60; ++j)
                for (int i = 0; i < 60; ++i) {
                    const bool bone = i >= 20 && i < 36 && j >= 22 && j < 38 && k >= 22 && k < 38;
                    v->setValue(i, j, k, bone ? 700 : 40);
                }
        TransferFunction tf;
        tf.setStiffnessCurve(stiffness::ctBoneRigid());
        DeformationEngine e(g, 30);
        e.setMaterialSource(v, tf);
        // Grab soft tissue next to the bone and pull it into the bone: the bone must follow as one piece.
        // Not anchored (influence 0): anchored, the bone would reach beyond the influence distance and stay.
        const DeformationDelta d = e.grab(glm::dvec3(16.0, 30.0, 30.0), 6.0, glm::dvec3(6.0, 2.0, 0.0), 0.0);
        QVERIFY(!d.isEmpty());
        QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
        const glm::ivec3 n = e.nodes();
        glm::vec3 ref(0.0f);
        int rigid = 0;
        for (int c = 0; c < n.z; ++c)
            for (int b = 0; b < n.y; ++b)
                for (int a = 0; a < n.x; ++a) {
                    const std::int64_t i = e.field().nodeIndex(a, b, c);
                    if (e.nodeClass(i) != TissueClass::Bone)
                        continue;
                    if (rigid++ == 0)
                        ref = e.field().at(i);
                    QVERIFY2(glm::length(e.field().at(i) - ref) < 1e-5f,
                        "a rigid node moved differently from the rest of the bone");
                }
        QVERIFY(rigid > 100);
        qInfo("bone (%d nodes) translated by (%.3f, %.3f, %.3f) mm", rigid, ref.x, ref.y, ref.z);
        QVERIFY(ref.x > 1.0f);
    }

    void resolutionIndependence()
    {
        const VolumeGeometry g = cube(64, 1.0);
        const glm::dvec3 pt(32.0, 32.0, 32.0);
        const glm::dvec3 dragV(6.0, 0.0, -3.0);
        const double dragLen = glm::length(dragV);
        std::vector<DisplacementField> fields;
        for (int nodes : { 16, 32, 64 }) {
            DeformationEngine e(g, nodes);
            // A 16 mm probe: at the palpation limits the deformation is only as wide as the probe plus D / 0.3, so
            // a probe must span about four nodes of the coarsest grid (4.3 mm at 16^3) to be resolved there; at
            // 12 mm the 16^3 field's edge is a node spacing wider (18.6 % of the drag, against 3.2 % at 32^3).
            e.grab(pt, 16.0, dragV);
            QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
            fields.push_back(e.field());
        }
        // Compare at the same physical points: a 24^3 lattice over the box.
        for (int f = 0; f < 2; ++f) {
            double worst = 0.0, sum2 = 0.0;
            int count = 0;
            for (int c = 0; c < 24; ++c)
                for (int b = 0; b < 24; ++b)
                    for (int a = 0; a < 24; ++a) {
                        const glm::dvec3 x = (glm::dvec3(a, b, c) + 0.5) / 24.0 * g.boxSizeMm();
                        const double diff = glm::length(fields[std::size_t(f)].sample(x) - fields[2].sample(x));
                        worst = std::max(worst, diff);
                        sum2 += diff * diff;
                        ++count;
                    }
            const int n = f == 0 ? 16 : 32;
            qInfo("grab of %.2f mm: %d^3 vs 64^3 differ by at most %.3f mm (%.1f%% of the drag), rms %.3f mm", dragLen,
                n, worst, 100.0 * worst / dragLen, std::sqrt(sum2 / count));
            QVERIFY(worst <= 0.10 * dragLen);
        }
    }

    void inverseAccuracy_data()
    {
        QTest::addColumn<int>("volumeVoxels");
        QTest::addColumn<int>("gridNodes");
        QTest::addColumn<bool>("diagonal");
        // A 64 mm box with 2 mm nodes, strokes of up to 12 mm; and a head-sized 256 mm box with the default 32^3 grid
        // (8 mm nodes: s is interpolated over cells eight voxels wide), the strokes twice as long (up to 25 mm).
        QTest::newRow("64mm, 32^3, axis-aligned") << 64 << 32 << false;
        QTest::newRow("64mm, 32^3, diagonal+push") << 64 << 32 << true;
        QTest::newRow("256mm, 32^3, axis-aligned") << 256 << 32 << false;
        QTest::newRow("256mm, 32^3, diagonal+push") << 256 << 32 << true;
    }

    void inverseAccuracy()
    {
        // DisplacementField::inverse: iteration 1 reads the inverse start s (solved at the nodes, interpolated),
        // iterations 2.. are Newton steps with the cell's exact Jacobian. At the tissue limits |du/dX| reaches
        // compression + 2 shear = 0.98 (and void stretches by up to 3), where the old fixed-point step X <- y - u(X)
        // stalls; Newton needs four iterations in all for a hundredth of a voxel (measured, printed here).
        QFETCH(int, volumeVoxels);
        QFETCH(int, gridNodes);
        QFETCH(bool, diagonal);
        const VolumeGeometry g = cube(volumeVoxels, 1.0);
        const double k = volumeVoxels > 64 ? 2.0 : 1.0; // longer strokes in the bigger box, placed by its size
        const double at = volumeVoxels / 64.0;
        DeformationEngine e(g, gridNodes);
        if (diagonal) {
            e.grab(at * glm::dvec3(30.0, 32.0, 34.0), k * 10.0, k * glm::dvec3(8.0, -4.0, 3.0));
            e.grab(at * glm::dvec3(20.0, 40.0, 30.0), k * 8.0, k * glm::dvec3(-3.0, 2.0, 5.0));
            e.push(at * glm::dvec3(40.0, 25.0, 30.0), k * 5.0);
        } else {
            e.grab(at * glm::dvec3(30.0, 32.0, 34.0), k * 10.0, k * glm::dvec3(9.0, 0.0, 0.0));
            e.grab(at * glm::dvec3(24.0, 40.0, 30.0), k * 8.0, k * glm::dvec3(-6.0, 0.0, 0.0));
        }
        QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
        auto worstResidual = [&](int iterations) {
            std::mt19937 rng(3);
            std::uniform_real_distribution<double> pos(0.0, double(volumeVoxels));
            double worst = 0.0;
            for (int i = 0; i < 20000; ++i) {
                const glm::dvec3 y(pos(rng), pos(rng), pos(rng));
                worst = std::max(worst, glm::length(e.field().forward(e.field().inverse(y, iterations)) - y));
            }
            return worst / g.minSpacing(); // voxels
        };
        int needed = 1;
        while (needed < 20 && worstResidual(needed) > 0.01)
            ++needed;
        const RenderSettings defaults;
        const double interactive = worstResidual(defaults.interactiveInverseIterations);
        const double refined = worstResidual(defaults.inverseIterations);
        qInfo("max |u| %.2f mm: |phi(phi^-1(y)) - y| %.5f voxel interactive (%d), %.6f refined (%d), %.4f from the "
              "start alone; "
              "%d reach 0.01 voxel",
            double(e.field().maxMagnitude()), interactive, defaults.interactiveInverseIterations, refined,
            defaults.inverseIterations, worstResidual(1), needed);
        // Newton from the inverse start converges quadratically once inside a cell's basin: the interactive frame
        // within a tenth of a voxel, the refined frame within a fiftieth (issue 14's goals).
        QVERIFY(interactive <= 0.1);
        QVERIFY(refined <= 0.02);
    }

    void inverseStartIsAFunctionOfTheField()
    {
        // s after strokes, undos and redos (each solved again only near the changed nodes) equals s solved from
        // scratch for the same field, bit for bit: renderers and exports see one inverse whatever the history.
        const VolumeGeometry g = cube(128, 1.0);
        DeformationEngine e(g, 32);
        (void)e.field().inverseStart();
        const DeformationDelta a = e.grab(glm::dvec3(60.0, 64.0, 68.0), 10.0, glm::dvec3(8.0, -4.0, 3.0));
        (void)e.field().inverseStart();
        const std::int64_t afterFirst = e.field().inverseStartLastSolvedNodes();
        const DeformationDelta b = e.grab(glm::dvec3(14.0, 16.0, 110.0), 3.0, glm::dvec3(0.0, 1.5, 0.0));
        (void)e.field().inverseStart();
        qInfo("a small stroke solved s again at %lld of %lld nodes", qlonglong(e.field().inverseStartLastSolvedNodes()),
            qlonglong(e.field().nodeCount()));
        QVERIFY2(e.field().inverseStartLastSolvedNodes() < e.field().nodeCount() / 4,
            "a local stroke solves only near its nodes");
        e.revert(b);
        (void)e.field().inverseStart();
        e.apply(b);
        e.push(glm::dvec3(80.0, 50.0, 60.0), 5.0);
        e.revert(a);
        const std::vector<glm::vec3> incremental = e.field().inverseStart();
        DisplacementField fresh(e.field().nodes(), e.field().boxSizeMm());
        fresh.mutableValues() = e.field().values();
        fresh.touch();
        QCOMPARE(fresh.inverseStart().size(), incremental.size());
        QVERIFY(fresh.inverseStart() == incremental);
        QVERIFY(afterFirst > 0);
        // And s is the inverse at the nodes: phi(y_n + s(y_n)) = y_n.
        double worst = 0.0;
        for (int c = 0; c < e.field().nodes().z; ++c)
            for (int b2 = 0; b2 < e.field().nodes().y; ++b2)
                for (int a2 = 0; a2 < e.field().nodes().x; ++a2) {
                    const glm::dvec3 y = e.field().nodeRestPosition(a2, b2, c);
                    const glm::dvec3 x = y + glm::dvec3(incremental[std::size_t(e.field().nodeIndex(a2, b2, c))]);
                    worst = std::max(worst, glm::length(e.field().forward(x) - y));
                }
        QVERIFY2(worst < 1e-4, qPrintable(QString::number(worst)));
    }

    void pushMovesNodesOutOfTheSphere()
    {
        // A probe pressing into the -x face: every node it covers can leave along one side, so the push is
        // feasible within the limits and no node may stay inside (up to the float rounding of positions).
        const VolumeGeometry g = cube(64, 1.0);
        ChainMailParams p;
        p.pinBorder = false; // the face it presses on must give way
        DeformationEngine e(g, 32, p);
        const double r = 12.0;
        const glm::dvec3 c(-8.0, 30.0, 33.0);
        auto depthInside = [&](int *count) {
            double worst = 0.0;
            const glm::ivec3 n = e.nodes();
            for (int cc = 0; cc < n.z; ++cc)
                for (int b = 0; b < n.y; ++b)
                    for (int a = 0; a < n.x; ++a) {
                        const glm::dvec3 p = e.field().nodeRestPosition(a, b, cc)
                            + glm::dvec3(e.field().at(e.field().nodeIndex(a, b, cc)));
                        const double depth = r - glm::length(p - c);
                        if (depth > 0.0 && count)
                            ++*count;
                        worst = std::max(worst, depth);
                    }
            return worst;
        };
        int before = 0;
        QVERIFY(depthInside(&before) > 2.0);
        QVERIFY(before > 5);
        const DeformationDelta d = e.push(c, r);
        QVERIFY(!d.isEmpty());
        QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
        const double left = depthInside(nullptr);
        qInfo("push: %d nodes were inside, deepest left %.5f mm inside", before, left);
        QVERIFY(left <= 1e-3);
    }

    void pinnedBorderNeverMoves()
    {
        const VolumeGeometry g = cube(40, 1.0);
        ChainMailParams p;
        p.pinBorder = true;
        DeformationEngine e(g, 16, p);
        // 3 nodes from the border the slack cannot absorb 20 mm: the grab is scaled down, not the pins moved.
        const DeformationDelta d = e.grab(glm::dvec3(8.0, 20.0, 20.0), 4.0, glm::dvec3(-20.0, 0.0, 0.0));
        QVERIFY(d.appliedScale < 1.0);
        QVERIFY(d.appliedScale > 0.0);
        QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
        const glm::ivec3 n = e.nodes();
        for (int c = 0; c < n.z; ++c)
            for (int b = 0; b < n.y; ++b)
                for (int a = 0; a < n.x; ++a)
                    if (a == 0 || b == 0 || c == 0 || a == n.x - 1 || b == n.y - 1 || c == n.z - 1)
                        QCOMPARE(e.field().at(e.field().nodeIndex(a, b, c)), glm::vec3(0.0f));
    }

    void saturatedGrabGoesAsFarAsTheLinksAllow()
    {
        // One node three links from the pinned face x = 0, pulled 20 mm towards it: its links can close by
        // compression * h each, so it stops at exactly 3 * compression * h from rest (every other held node is
        // farther by shear or diagonal paths), and a longer drag moves it no further.
        const VolumeGeometry g = cube(40, 1.0);
        ChainMailParams p;
        p.pinBorder = true;
        for (double drag : { 20.0, 40.0 }) {
            DeformationEngine e(g, 16, p);
            const glm::dvec3 h = e.field().nodeSpacingMm();
            const glm::dvec3 at = e.field().nodeRestPosition(3, 8, 8);
            // No anchoring (an influence beyond the box): only the faces hold.
            const DeformationDelta d = e.grab(at, 0.5 * h.x, glm::dvec3(-drag, 0.0, 0.0), 100.0);
            const double limit = 3.0 * p.tissue[std::size_t(TissueClass::Soft)].compression * h.x;
            const double moved = -double(e.field().at(e.field().nodeIndex(3, 8, 8)).x);
            qInfo("drag %.0f mm: moved %.4f mm, the links allow %.4f mm", drag, moved, limit);
            QVERIFY2(std::abs(moved - limit) < 1e-3, qPrintable(QString::number(moved)));
            QVERIFY(std::abs(d.appliedScale - moved / drag) < 1e-3);
            QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
            QCOMPARE(e.field().at(e.field().nodeIndex(0, 8, 8)), glm::vec3(0.0f));
        }
    }

    void relaxationSmoothsWithinLimits()
    {
        const VolumeGeometry g = cube(64, 1.0);
        ChainMailParams p;
        DeformationEngine plain(g, 32, p);
        p.relaxIterations = 10;
        DeformationEngine relaxed(g, 32, p);
        for (DeformationEngine *e : { &plain, &relaxed })
            e->grab(glm::dvec3(32.0), 8.0, glm::dvec3(5.0, 0.0, 0.0));
        QVERIFY(relaxed.maxConstraintViolationMm() <= linkTolMm);
        // Roughness: the summed squared second difference along x of u_x.
        auto roughness = [](const DisplacementField &f) {
            double s = 0.0;
            const glm::ivec3 n = f.nodes();
            for (int c = 0; c < n.z; ++c)
                for (int b = 0; b < n.y; ++b)
                    for (int a = 1; a + 1 < n.x; ++a) {
                        const double d2 = f.at(f.nodeIndex(a - 1, b, c)).x - 2.0 * f.at(f.nodeIndex(a, b, c)).x
                            + f.at(f.nodeIndex(a + 1, b, c)).x;
                        s += d2 * d2;
                    }
            return s;
        };
        qInfo("roughness plain %.4f relaxed %.4f", roughness(plain.field()), roughness(relaxed.field()));
        QVERIFY(roughness(relaxed.field()) < roughness(plain.field()));
        QVERIFY(relaxed.field() != plain.field());
    }

    void undoRedoIsBitExact()
    {
        const VolumeGeometry g = cube(48, 1.0);
        DeformationEngine e(g, 24);
        std::vector<DeformationDelta> deltas;
        deltas.push_back(e.grab(glm::dvec3(20.0, 24.0, 24.0), 6.0, glm::dvec3(3.3, 1.1, -0.7)));
        deltas.push_back(e.push(glm::dvec3(30.0, 22.0, 26.0), 4.0));
        deltas.push_back(e.grab(glm::dvec3(25.0, 25.0, 20.0), 9.0, glm::dvec3(-2.0, 4.0, 1.0)));
        deltas.push_back(e.reset());
        deltas.push_back(e.grab(glm::dvec3(10.0, 10.0, 10.0), 5.0, glm::dvec3(1.0, 1.0, 1.0)));
        const DisplacementField after = e.field();
        const StrokeLog log = e.strokes();
        QCOMPARE(log.size(), 5);
        for (auto it = deltas.rbegin(); it != deltas.rend(); ++it)
            e.revert(*it);
        QVERIFY(e.field().isZero());
        QVERIFY(e.strokes().isEmpty());
        for (const DeformationDelta &d : deltas)
            e.apply(d);
        QVERIFY(e.field() == after);
        QVERIFY(e.strokes() == log);
        QVERIFY(std::memcmp(e.field().values().data(), after.values().data(), after.values().size() * sizeof(glm::vec3))
            == 0);
    }

    void resolutionChangeResamples()
    {
        const VolumeGeometry g = cube(64, 1.0);
        DeformationEngine e(g, 32);
        e.grab(glm::dvec3(32.0), 10.0, glm::dvec3(4.0, 0.0, 0.0));
        const glm::dvec3 probe(30.0, 33.0, 31.0);
        const glm::dvec3 before = e.field().sample(probe);
        e.setResolution(glm::ivec3(63));
        QCOMPARE(e.nodes(), glm::ivec3(63));
        QVERIFY(glm::length(e.field().sample(probe) - before) < 0.05);
        QVERIFY(e.maxConstraintViolationMm() <= linkTolMm);
    }
};

QTEST_GUILESS_MAIN(TestChainMail)
#include "tst_chainmail.moc"
