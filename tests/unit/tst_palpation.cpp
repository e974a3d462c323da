// SPDX-License-Identifier: MIT
// What palpation must do with the defaults a user gets (issue 14): local grabs, void air, dents where the probe
// pushes, rigid bone, anchored surroundings, no fold-over, an inverse exact enough for the renderer, and the
// strokes script. On a synthetic head (a soft-tissue ball in air with a skull shell, CT values) and on the
// built-in phantom.
#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/jacobian.h"
#include "core/deform/stiffnesspresets.h"
#include "core/deform/strokeplayer.h"
#include "core/deform/strokescript.h"
#include "core/io/volumeloader.h"
#include "core/raycast/rendersettings.h"
#include "core/tf/initialtransferfunction.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace palpate;

namespace {

constexpr double headRadiusMm = 80.0;
constexpr double skullInnerMm = 58.0, skullOuterMm = 72.0;

// 128^3 voxels of 2 mm: air (-1000 HU) around a soft-tissue ball (40 HU) with a 14 mm skull (1000 HU) 8 mm
// under its surface (thick enough that its nodes connect at the 8 mm grid); modality CT, so air is void by
// value as well as by the TF.
VolumePtr syntheticHead()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(128);
    g.spacing = glm::dvec3(2.0);
    g.origin = glm::dvec3(-127.0);
    VolumePtr v = Volume::create(g, VoxelType::Int16);
    const glm::dvec3 c(63.5);
    for (int k = 0; k < 128; ++k)
        for (int j = 0; j < 128; ++j)
            for (int i = 0; i < 128; ++i) {
                const double r = 2.0 * glm::length(glm::dvec3(i, j, k) - c);
                const int hu = r > headRadiusMm ? -1000 : (r > skullInnerMm && r < skullOuterMm) ? 1000 : 40;
                v->dataAs<std::int16_t>()[v->linearIndex(i, j, k)] = std::int16_t(hu);
            }
    v->metadata.insert(QStringLiteral("Modality"), QStringLiteral("CT"));
    v->markModified();
    return v;
}

TransferFunction headTf()
{
    TransferFunction tf;
    tf.setPoints({ { -1000.0, glm::vec3(0.0f), 0.0 }, { -300.0, glm::vec3(0.0f), 0.0 },
        { 0.0, glm::vec3(0.8f, 0.5f, 0.4f), 0.3 }, { 1200.0, glm::vec3(1.0f), 0.9 } });
    return tf;
}

struct Subject
{
    VolumePtr volume;
    TransferFunction tf;
    // The first visible point on the ray from the right through the centre (the phantom's head reaches to 10 mm
    // of the box at the front, the pinned faces would hold it; at the sides there are 40 mm of air).
    glm::dvec3 surfaceBox { 0.0 };
};

Subject subject(const QString &name)
{
    Subject s;
    if (name == QLatin1String("synthetic")) {
        s.volume = syntheticHead();
        s.tf = headTf();
    } else {
        const LoadResult r = loadVolume(QStringLiteral("phantom:shepp-logan:128"));
        s.volume = r.volume;
        s.tf = initialTransferFunction(*r.volume);
    }
    return s;
}

std::unique_ptr<DeformationEngine> engineFor(Subject &s);

// The subject with its surface point found.
Subject subjectWithSurface(const QString &name)
{
    Subject s = subject(name);
    engineFor(s);
    return s;
}

std::unique_ptr<DeformationEngine> engineFor(Subject &s)
{
    auto e = std::make_unique<DeformationEngine>(s.volume->geometry(), DeformationGrid::defaultNodes);
    e->setMaterialSource(s.volume, s.tf);
    const VolumeGeometry &g = s.volume->geometry();
    const glm::dvec3 centre = DeformationGrid::lpsFromBoxMm(g, 0.5 * g.boxSizeMm());
    for (double t = -200.0; t < 200.0; t += 0.25) {
        const glm::dvec3 b = DeformationGrid::boxMmFromLps(g, centre + glm::dvec3(t, 0.0, 0.0));
        if (glm::all(glm::greaterThanEqual(b, glm::dvec3(0.0))) && glm::all(glm::lessThanEqual(b, g.boxSizeMm()))
            && e->isTissueAt(b)) {
            s.surfaceBox = b;
            break;
        }
    }
    return e;
}

// The ray's direction, right to left (LPS +x), in box axes.
glm::dvec3 inwardBox(const Subject &s)
{
    return DeformationGrid::boxVectorFromLps(s.volume->geometry(), glm::dvec3(1.0, 0.0, 0.0));
}

glm::dvec3 superiorBox(const Subject &s)
{
    return DeformationGrid::boxVectorFromLps(s.volume->geometry(), glm::dvec3(0.0, 0.0, 1.0));
}

ScriptedStroke grabStroke(const Subject &s, const glm::dvec3 &atBox, const glm::dvec3 &dragBox, double r)
{
    const VolumeGeometry &g = s.volume->geometry();
    return { ScriptedStroke::Tool::Grab, DeformationGrid::lpsFromBoxMm(g, atBox),
        DeformationGrid::lpsVectorFromBox(g, dragBox), r, DeformationEngine::defaultInfluenceMm(r) };
}

ScriptedStroke pushStroke(const Subject &s, const glm::dvec3 &fromBox, const glm::dvec3 &toBox, double r)
{
    const VolumeGeometry &g = s.volume->geometry();
    return { ScriptedStroke::Tool::Push, DeformationGrid::lpsFromBoxMm(g, fromBox),
        DeformationGrid::lpsFromBoxMm(g, toBox), r, DeformationEngine::defaultInfluenceMm(r) };
}

// The largest |u| of tissue nodes whose rest position lies farther than `distance` from `centre`.
double maxTissueBeyond(const DeformationEngine &e, const glm::dvec3 &centre, double distance)
{
    double worst = 0.0;
    const DisplacementField &f = e.field();
    const glm::ivec3 n = f.nodes();
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const std::int64_t i = f.nodeIndex(a, b, c);
                if (e.nodeClass(i) != TissueClass::Void && glm::length(f.nodeRestPosition(a, b, c) - centre) > distance)
                    worst = std::max(worst, double(glm::length(f.at(i))));
            }
    return worst;
}

} // namespace

class TestPalpation : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void subjects_data()
    {
        QTest::addColumn<QString>("name");
        QTest::newRow("synthetic head") << QStringLiteral("synthetic");
        QTest::newRow("phantom") << QStringLiteral("phantom");
    }

    void grabIsLocal_data() { subjects_data(); }
    void grabIsLocal()
    {
        QFETCH(QString, name);
        Subject s = subjectWithSurface(name);
        for (double drag : { 10.0, 20.0 }) {
            auto e = engineFor(s);
            const double r = 20.0;
            StrokePlayer::play(*e, grabStroke(s, s.surfaceBox, drag * superiorBox(s), r));
            const double moved = glm::length(e->field().sample(s.surfaceBox));
            const double far = maxTissueBeyond(*e, s.surfaceBox, 3.0 * r);
            qInfo("%s: grab %.0f mm: grabbed point %.2f D, tissue beyond 3r at most %.3f mm", qPrintable(name), drag,
                moved / drag, far);
            // The phantom's surface is its skull, which its preset makes bone: a 20 mm pull on it saturates below
            // 0.8 D (bone stays or moves as one; README, "Deformation model"), so only the 10 mm grab is held to it.
            if (name == QLatin1String("synthetic") || drag <= 10.0)
                QVERIFY2(moved >= 0.8 * drag, qPrintable(QString::number(moved)));
            QVERIFY2(far <= 0.05 * drag, qPrintable(QString::number(far)));
        }
    }

    void dragTheTissueCannotFollowSaturates()
    {
        Subject s = subjectWithSurface(QStringLiteral("synthetic"));
        auto e = engineFor(s);
        const DeformationDelta d = e->grab(s.surfaceBox, 20.0, 120.0 * superiorBox(s));
        QVERIFY(d.appliedScale < 1.0);
        QVERIFY(d.appliedScale > 0.0);
        QCOMPARE(maxTissueBeyond(*e, s.surfaceBox, 60.0), 0.0);
    }

    void pushInAirMovesNothing_data() { subjects_data(); }
    void pushInAirMovesNothing()
    {
        QFETCH(QString, name);
        Subject s = subjectWithSurface(name);
        auto e = engineFor(s);
        const double r = 15.0;
        const glm::dvec3 c = s.surfaceBox - (r + 4.0) * inwardBox(s);
        const StrokePlayer::Played p = StrokePlayer::play(*e, pushStroke(s, c, c + 30.0 * superiorBox(s), r));
        QVERIFY(p.delta.isEmpty());
        QVERIFY(e->field().isZero());
        QVERIFY(e->strokes().isEmpty()); // and the log holds none of it
    }

    void pushDentsWhereItPushes_data() { subjects_data(); }
    void pushDentsWhereItPushes()
    {
        QFETCH(QString, name);
        Subject s = subjectWithSurface(name);
        const double r = 15.0;
        const glm::dvec3 in = inwardBox(s);
        for (double depth : { 10.0, 40.0 }) {
            auto e = engineFor(s);
            const glm::dvec3 touching = s.surfaceBox - r * in;
            // Touching alone changes nothing.
            QVERIFY(StrokePlayer::play(*e, pushStroke(s, touching - 0.5 * in, touching - 0.5 * in, r)).delta.isEmpty());
            StrokePlayer::play(*e, pushStroke(s, touching, touching + depth * in, r));
            const double dent = glm::dot(e->field().sample(s.surfaceBox), in);
            const double far = maxTissueBeyond(*e, s.surfaceBox, 60.0);
            qInfo("%s: push %.0f mm in: dent %.2f mm, tissue beyond 60 mm at most %.3f mm", qPrintable(name), depth,
                dent, far);
            // The phantom's surface is its skull, bone in its preset and anchored beyond the influence distance: it
            // may not bend (boneIsRigid), so only the soft layer at its edge gives way, and only the tissue surface
            // of the synthetic head is held to the 7 mm dent.
            if (depth == 10.0 && name == QLatin1String("synthetic"))
                QVERIFY2(dent >= 7.0, qPrintable(QString::number(dent)));
            QVERIFY2(far <= 0.5, qPrintable(QString::number(far)));
        }
    }

    void boneIsRigid()
    {
        Subject s = subjectWithSurface(QStringLiteral("synthetic"));
        s.tf.setStiffnessCurve(stiffness::ctBoneRigid());
        for (bool intoBone : { false, true }) {
            auto e = engineFor(s);
            // A push through the scalp onto the skull, and a grab of the scalp sideways.
            const glm::dvec3 in = inwardBox(s);
            if (intoBone)
                StrokePlayer::play(*e, pushStroke(s, s.surfaceBox - 15.0 * in, s.surfaceBox + 12.0 * in, 15.0));
            else
                StrokePlayer::play(*e, grabStroke(s, s.surfaceBox + 2.0 * in, 15.0 * superiorBox(s), 20.0));
            QVERIFY(!e->field().isZero());
            // Each connected body of bone nodes (6-neighbours) moved as one.
            const glm::ivec3 n = e->nodes();
            std::vector<int> body(std::size_t(e->field().nodeCount()), -1);
            int bodies = 0, count = 0;
            double moved = 0.0;
            for (std::int64_t i = 0; i < e->field().nodeCount(); ++i) {
                if (e->nodeClass(i) != TissueClass::Bone || body[std::size_t(i)] >= 0)
                    continue;
                std::vector<std::int64_t> stack { i };
                body[std::size_t(i)] = bodies;
                const glm::vec3 ref = e->field().at(i);
                while (!stack.empty()) {
                    const std::int64_t j = stack.back();
                    stack.pop_back();
                    ++count;
                    QVERIFY2(glm::length(e->field().at(j) - ref) < 1e-5f, "bone bent");
                    moved = std::max(moved, double(glm::length(ref)));
                    const glm::ivec3 c(int(j % n.x), int((j / n.x) % n.y), int(j / (std::int64_t(n.x) * n.y)));
                    for (int a = 0; a < 3; ++a)
                        for (int sign = -1; sign <= 1; sign += 2) {
                            glm::ivec3 d = c;
                            d[a] += sign;
                            if (d[a] < 0 || d[a] >= n[a])
                                continue;
                            const std::int64_t k = e->field().nodeIndex(d.x, d.y, d.z);
                            if (e->nodeClass(k) == TissueClass::Bone && body[std::size_t(k)] < 0) {
                                body[std::size_t(k)] = bodies;
                                stack.push_back(k);
                            }
                        }
                }
                ++bodies;
            }
            QVERIFY(count > 100);
            qInfo("%s: %d bone nodes in %d bodies, each moved as one (at most %.3f mm)",
                intoBone ? "push onto the skull" : "grab of the scalp", count, bodies, moved);
        }
    }

    void anchoredAndInsideTheBox()
    {
        Subject s = subjectWithSurface(QStringLiteral("synthetic"));
        auto e = engineFor(s);
        std::mt19937 rng(5);
        std::uniform_real_distribution<double> unit(-1.0, 1.0);
        const glm::dvec3 box = s.volume->geometry().boxSizeMm();
        for (int i = 0; i < 8; ++i) {
            const glm::dvec3 at = glm::clamp(
                0.5 * box + 70.0 * glm::dvec3(unit(rng), unit(rng), unit(rng)), glm::dvec3(2.0), box - 2.0);
            const double influence = 40.0;
            ScriptedStroke st = grabStroke(s, at, 30.0 * glm::dvec3(unit(rng), unit(rng), unit(rng)), 15.0);
            st.influence = influence;
            const DisplacementField before = e->field();
            StrokePlayer::play(*e, st);
            const glm::ivec3 n = e->nodes();
            for (int c = 0; c < n.z; ++c)
                for (int b = 0; b < n.y; ++b)
                    for (int a = 0; a < n.x; ++a) {
                        const std::int64_t j = e->field().nodeIndex(a, b, c);
                        const glm::dvec3 rest = e->field().nodeRestPosition(a, b, c);
                        const bool face = a == 0 || b == 0 || c == 0 || a == n.x - 1 || b == n.y - 1 || c == n.z - 1;
                        const bool tissue = e->nodeClass(j) != TissueClass::Void;
                        if ((face && tissue) || (tissue && glm::length(rest - at) > influence))
                            QVERIFY2(e->field().at(j) == before.at(j), "an anchored node moved");
                        // Air on a face slides along it only.
                        for (int k = 0; k < 3; ++k) {
                            const int ck = k == 0 ? a : k == 1 ? b : c;
                            if (ck == 0 || ck == n[k] - 1)
                                QVERIFY2(e->field().at(j)[k] == before.at(j)[k], "a face node left its face");
                        }
                        const glm::dvec3 p = rest + glm::dvec3(e->field().at(j));
                        QVERIFY(glm::all(glm::greaterThanEqual(p, glm::dvec3(-1e-4)))
                            && glm::all(glm::lessThanEqual(p, box + 1e-4)));
                    }
        }
    }

    void randomStrokesNeverFold()
    {
        Subject s = subjectWithSurface(QStringLiteral("synthetic"));
        s.tf.setStiffnessCurve(stiffness::ctBoneRigid());
        auto e = engineFor(s);
        std::mt19937 rng(9);
        std::uniform_real_distribution<double> unit(-1.0, 1.0), rad(8.0, 30.0);
        const glm::dvec3 box = s.volume->geometry().boxSizeMm();
        for (int i = 0; i < 30; ++i) {
            const glm::dvec3 at = glm::clamp(
                0.5 * box + 80.0 * glm::dvec3(unit(rng), unit(rng), unit(rng)), glm::dvec3(2.0), box - 2.0);
            const double r = rad(rng);
            if (i % 3 == 2)
                StrokePlayer::play(*e,
                    pushStroke(s, at,
                        glm::clamp(at + 25.0 * glm::dvec3(unit(rng), unit(rng), unit(rng)), glm::dvec3(0.0), box), r));
            else
                StrokePlayer::play(*e, grabStroke(s, at, 40.0 * glm::dvec3(unit(rng), unit(rng), unit(rng)), r));
            const double det = Jacobian::minimumDeterminant(e->field());
            QVERIFY2(det > 0.0, qPrintable(QStringLiteral("stroke %1: det J %2").arg(i).arg(det)));
        }
        QVERIFY(e->field().maxMagnitude() > 5.0f);
        // Between the corners too: random points of every cell.
        std::uniform_real_distribution<double> pos(0.0, 1.0);
        double worst = 1e9;
        for (int i = 0; i < 50000; ++i)
            worst
                = std::min(worst, Jacobian::determinantAt(e->field(), glm::dvec3(pos(rng), pos(rng), pos(rng)) * box));
        qInfo("after 30 random strokes: smallest det J %.3f", worst);
        QVERIFY(worst > 0.0);
    }

    void inverseMeetsTheRenderersGoals()
    {
        // |phi(phi^-1(y)) - y| over random points where the field moves, after a grab, a push and a diagonal grab:
        // at most 0.1 voxel with the interactive frame's iterations, 0.02 with the refined frame's.
        Subject s = subjectWithSurface(QStringLiteral("synthetic"));
        auto e = engineFor(s);
        const glm::dvec3 in = inwardBox(s), up = superiorBox(s);
        StrokePlayer::play(*e, grabStroke(s, s.surfaceBox, 20.0 * up, 20.0));
        StrokePlayer::play(
            *e, pushStroke(s, s.surfaceBox - 15.0 * in + 30.0 * up, s.surfaceBox - 5.0 * in + 30.0 * up, 15.0));
        StrokePlayer::play(*e, grabStroke(s, s.surfaceBox - 20.0 * up + 4.0 * in, glm::dvec3(-12.0, 9.0, 7.0), 20.0));
        const DisplacementField &f = e->field();
        QVERIFY(f.maxMagnitude() > 15.0f);
        glm::dvec3 lo(1e30), hi(-1e30);
        const glm::ivec3 n = f.nodes();
        for (int c = 0; c < n.z; ++c)
            for (int b = 0; b < n.y; ++b)
                for (int a = 0; a < n.x; ++a)
                    if (f.at(f.nodeIndex(a, b, c)) != glm::vec3(0.0f)) {
                        lo = glm::min(lo, f.nodeRestPosition(a, b, c) - f.nodeSpacingMm());
                        hi = glm::max(hi, f.nodeRestPosition(a, b, c) + f.nodeSpacingMm());
                    }
        std::mt19937 rng(3);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        const RenderSettings defaults;
        double worst[2] = { 0.0, 0.0 };
        int count = 0;
        while (count < 20000) {
            const glm::dvec3 y = lo + (hi - lo) * glm::dvec3(unit(rng), unit(rng), unit(rng));
            if (glm::length(f.sample(y)) < 1e-3)
                continue;
            ++count;
            const int ks[2] = { defaults.interactiveInverseIterations, defaults.inverseIterations };
            for (int i = 0; i < 2; ++i)
                worst[i] = std::max(
                    worst[i], glm::length(f.forward(f.inverse(y, ks[i])) - y) / s.volume->geometry().minSpacing());
        }
        qInfo("worst |phi(phi^-1(y)) - y|: interactive (%d) %.5f voxel, refined (%d) %.6f voxel",
            defaults.interactiveInverseIterations, worst[0], defaults.inverseIterations, worst[1]);
        QVERIFY(worst[0] <= 0.1);
        QVERIFY(worst[1] <= 0.02);
    }

    void strokesScriptRoundTrip()
    {
        Subject s = subjectWithSurface(QStringLiteral("synthetic"));
        auto a = engineFor(s);
        const glm::dvec3 in = inwardBox(s);
        StrokePlayer::play(*a, grabStroke(s, s.surfaceBox, 12.0 * superiorBox(s), 20.0));
        StrokePlayer::play(*a, pushStroke(s, s.surfaceBox - 15.0 * in, s.surfaceBox - 5.0 * in, 15.0));
        const std::vector<ScriptedStroke> script = StrokeScript::fromLog(a->strokes(), s.volume->geometry());
        QCOMPARE(script.size(), std::size_t(2));
        QString err;
        const auto parsed = StrokeScript::parse(StrokeScript::write(script), s.volume->geometry(), &err);
        QVERIFY2(parsed, qPrintable(err));
        QVERIFY(*parsed == script);
        auto b = engineFor(s);
        for (const ScriptedStroke &st : *parsed)
            StrokePlayer::play(*b, st);
        // The grab replays exactly; the push from its first logged centre (its first contact: the steps before it
        // moved nothing and left no entry) to its last, in the player's steps, so within a fraction of its depth.
        const double diff = glm::length(b->field().sample(s.surfaceBox) - a->field().sample(s.surfaceBox));
        qInfo("replayed script differs at the surface point by %.3f mm", diff);
        QVERIFY(diff < 1.0);
        auto c = engineFor(s);
        StrokePlayer::play(*c, (*parsed)[0]);
        auto d = engineFor(s);
        StrokePlayer::play(*d, grabStroke(s, s.surfaceBox, 12.0 * superiorBox(s), 20.0));
        QVERIFY(c->field() == d->field());
    }

    void strokesScriptErrors_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("expected");
        QTest::newRow("not json") << QByteArray("{ strokes: ") << QStringLiteral("not valid JSON");
        QTest::newRow("no list") << QByteArray("{\"s\": []}") << QStringLiteral("\"strokes\" array");
        QTest::newRow("unknown tool") << QByteArray(
            R"({"strokes":[{"tool":"poke","at":[0,0,0],"drag":[1,0,0],"radius":5}]})")
                                      << QStringLiteral("stroke 1 (poke): unknown tool");
        QTest::newRow("outside") << QByteArray(R"({"strokes":[{"tool":"grab","at":[0,0,0],"drag":[1,0,0],"radius":5},
                                                             {"tool":"push","from":[0,0,0],"to":[900,0,0],"radius":5}]})")
                                 << QStringLiteral("stroke 2 (push): \"to\"");
        QTest::newRow("radius") << QByteArray(R"({"strokes":[{"tool":"grab","at":[0,0,0],"drag":[1,0,0],"radius":0}]})")
                                << QStringLiteral("stroke 1 (grab): \"radius\" must be a positive");
        QTest::newRow("influence") << QByteArray(
            R"({"strokes":[{"tool":"grab","at":[0,0,0],"drag":[1,0,0],"radius":3,"influence":-1}]})")
                                   << QStringLiteral("\"influence\" must be a positive");
        QTest::newRow("short vector") << QByteArray(
            R"({"strokes":[{"tool":"grab","at":[0,0],"drag":[1,0,0],"radius":3}]})")
                                      << QStringLiteral("three numbers");
    }
    void strokesScriptErrors()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, expected);
        QString err;
        QVERIFY(!StrokeScript::parse(json, syntheticHead()->geometry(), &err));
        QVERIFY2(err.contains(expected), qPrintable(err));
    }
};

QTEST_GUILESS_MAIN(TestPalpation)
#include "tst_palpation.moc"
