// SPDX-License-Identifier: MIT
// Undo and redo over many strokes: 200 random grab and push strokes (random radii, several moves each, with a
// few resets and grid changes among them) through the tools' stroke API and the workspace's stack; undoing
// all of them gives exactly the zero field, redoing all exactly the field (and stroke log) after the strokes.
#include "core/deform/deformationgrid.h"
#include "core/deform/deformdeltacomposer.h"
#include "core/phantom/sphericalshell.h"
#include "ui/deform/deformgridresolutioncommand.h"
#include "ui/deform/deformresetcommand.h"
#include "ui/deform/deformstrokecommand.h"
#include "ui/tools/grabtool.h"
#include "ui/tools/pushtool.h"
#include "ui/window/workspace.h"

#include "common/guitestmain.h"

#include <QUndoStack>

#include <cstring>
#include <random>

using namespace palpate;

namespace {

bool sameBits(const std::vector<glm::vec3> &a, const std::vector<glm::vec3> &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

bool allZeroBits(const std::vector<glm::vec3> &a)
{
    return std::all_of(a.begin(), a.end(), [](const glm::vec3 &v) {
        static const glm::vec3 zero(0.0f);
        return std::memcmp(&v, &zero, sizeof v) == 0;
    });
}

} // namespace

class TestUndoStrokes : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void composerKeepsFirstBeforeAndLastAfter()
    {
        DeformDeltaComposer c;
        c.begin(glm::ivec3(4));
        DeformationDelta a;
        a.nodes = { { 5, glm::vec3(0.0f), glm::vec3(1.0f) }, { 9, glm::vec3(2.0f), glm::vec3(3.0f) } };
        DeformationDelta b;
        b.nodes = { { 5, glm::vec3(1.0f), glm::vec3(4.0f) }, { 9, glm::vec3(3.0f), glm::vec3(2.0f) } };
        c.add(a);
        c.add(b);
        const DeformationDelta r = c.result();
        QCOMPARE(r.nodes.size(), std::size_t(1)); // node 9 ended where it began
        QCOMPARE(r.nodes[0].node, std::int64_t(5));
        QCOMPARE(r.nodes[0].before, glm::vec3(0.0f));
        QCOMPARE(r.nodes[0].after, glm::vec3(4.0f));
        QCOMPARE(r.dirtyMin, glm::ivec3(1, 1, 0));
        QCOMPARE(r.dirtyMax, glm::ivec3(1, 1, 0));
        c.addReverted(b);
        c.addReverted(a);
        QVERIFY(!c.changed());
        c.begin(glm::ivec3(4)); // reuse clears
        QVERIFY(c.result().isEmpty());
    }

    void randomStrokesUndoRedoExactly()
    {
        Workspace ws;
        VolumePtr shell = sphericalShell(32);
        QVERIFY(shell);
        ws.setVolume(shell, QStringLiteral("phantom:shell:32"), {});
        ws.setDeformationResolution(glm::ivec3(20));
        QUndoStack *stack = ws.undoStack();
        GrabTool grab(&ws);
        PushTool push(&ws);
        const VolumeGeometry g = shell->geometry();
        const glm::dvec3 lo = g.indexToPhysical(glm::dvec3(0.0));
        const glm::dvec3 hi = g.indexToPhysical(glm::dvec3(g.dims - 1));

        std::mt19937 rng(20261212);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        auto randomPoint = [&] { return glm::mix(lo, hi, glm::dvec3(unit(rng), unit(rng), unit(rng))); };
        auto randomDirection = [&] {
            const glm::dvec3 d(unit(rng) - 0.5, unit(rng) - 0.5, unit(rng) - 0.5);
            return glm::length(d) > 1e-3 ? glm::normalize(d) : glm::dvec3(0.0, 0.0, 1.0);
        };
        int strokes = 0, resets = 0, grids = 0;
        for (int i = 0; i < 200; ++i) {
            if (i % 37 == 36) { // a grid change now and then: undo must restore the old grid exactly
                const glm::ivec3 n = ws.deformation().nodes().x == 20 ? glm::ivec3(16) : glm::ivec3(20);
                stack->push(new GridResolutionCommand(&ws, n));
                ++grids;
            }
            if (i % 61 == 60 && !ws.deformation().field().isZero()) {
                stack->push(new ResetDeformationCommand(&ws));
                ++resets;
            }
            const double radius = 2.0 + 8.0 * unit(rng);
            const glm::dvec3 normal = randomDirection();
            const int moves = 1 + int(unit(rng) * 4);
            const int before = stack->count();
            if (unit(rng) < 0.5) {
                grab.setRadiusMm(radius);
                // On tissue, as a user grabs it (air is not held: a grab there changes nothing).
                glm::dvec3 start = randomPoint();
                for (int tries = 0;
                     tries < 100 && !ws.deformation().isTissueAt(DeformationGrid::boxMmFromLps(g, start)); ++tries)
                    start = randomPoint();
                QVERIFY(grab.beginGrab(start, normal));
                glm::dvec3 drag(0.0);
                for (int m = 0; m < moves; ++m) {
                    glm::dvec3 step = randomDirection() * (1.0 + 3.0 * unit(rng));
                    step -= glm::dot(step, normal) * normal; // in the view plane
                    drag += step;
                    grab.dragTo(start + drag);
                }
                grab.endStroke();
            } else {
                // Where tissue is now: at a node's deformed position, as a pick on screen would find it.
                const DisplacementField &field = ws.deformation().field();
                const glm::ivec3 n = field.nodes();
                glm::ivec3 node(int(unit(rng) * n.x) % n.x, int(unit(rng) * n.y) % n.y, int(unit(rng) * n.z) % n.z);
                for (int tries = 0; tries < 100
                     && ws.deformation().nodeClass(field.nodeIndex(node.x, node.y, node.z)) == TissueClass::Void;
                     ++tries)
                    node = glm::ivec3(
                        int(unit(rng) * n.x) % n.x, int(unit(rng) * n.y) % n.y, int(unit(rng) * n.z) % n.z);
                const glm::dvec3 box = field.nodeRestPosition(node.x, node.y, node.z)
                    + glm::dvec3(field.at(field.nodeIndex(node.x, node.y, node.z)));
                push.setRadiusMm(0.5 * radius);
                QVERIFY(push.beginPush(DeformationGrid::lpsFromBoxMm(g, box), normal));
                for (int m = 0; m < moves; ++m)
                    push.moveTo(push.centreLps() + randomDirection() * (radius * unit(rng)));
                push.endStroke();
            }
            QVERIFY(stack->count() == before || stack->count() == before + 1);
            strokes += stack->count() - before;
        }
        QVERIFY2(strokes > 150, qPrintable(QStringLiteral("only %1 strokes changed the field").arg(strokes)));
        QVERIFY(grids > 0 && resets > 0);
        const DeformationState after = ws.deformation().state();
        QVERIFY(!after.field.isZero());

        stack->setIndex(0);
        QCOMPARE(ws.deformation().nodes(), glm::ivec3(20));
        QVERIFY(allZeroBits(ws.deformation().field().values()));
        QVERIFY(ws.deformation().strokes().isEmpty());

        stack->setIndex(stack->count());
        QCOMPARE(ws.deformation().nodes(), after.field.nodes());
        QVERIFY(sameBits(ws.deformation().field().values(), after.field.values()));
        QVERIFY(ws.deformation().strokes() == after.strokes);

        // And half way back and forth again lands on the same fields.
        stack->setIndex(stack->count() / 2);
        const std::vector<glm::vec3> half = ws.deformation().field().values();
        stack->setIndex(stack->count());
        stack->setIndex(stack->count() / 2);
        QVERIFY(sameBits(ws.deformation().field().values(), half));
    }

    void cancelStrokeRestoresField()
    {
        Workspace ws;
        ws.setVolume(sphericalShell(32), QStringLiteral("phantom:shell:32"), {});
        ws.setDeformationResolution(glm::ivec3(16));
        PushTool push(&ws);
        push.setRadiusMm(6.0);
        const glm::dvec3 c = ws.volume()->geometry().indexToPhysical(glm::dvec3(16.0));
        QVERIFY(push.beginPush(c, glm::dvec3(0.0, 1.0, 0.0)));
        push.moveTo(c + glm::dvec3(4.0, 0.0, 0.0));
        QVERIFY(!ws.deformation().field().isZero());
        push.cancelStroke();
        QVERIFY(allZeroBits(ws.deformation().field().values()));
        QVERIFY(ws.deformation().strokes().isEmpty());
        QCOMPARE(ws.undoStack()->count(), 0);
    }
};

PALPATE_GUI_TEST_MAIN(TestUndoStrokes)
#include "tst_undostrokes.moc"
