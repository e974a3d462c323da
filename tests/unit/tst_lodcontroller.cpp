// SPDX-License-Identifier: MIT
// Interactive level of detail: converges on the target frame time without jumps, full quality when idle.
#include "render/lodcontroller.h"

#include <QtTest>

#include <cmath>

using namespace palpate;

class TestLodController : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void idleIsFullQuality()
    {
        LodController lod;
        QVERIFY(!lod.frameFinished(500.0));
        QCOMPARE(lod.resolutionScale(), 1.0);
        QCOMPARE(lod.sampleScale(), 1.0);
    }

    void convergesWithoutSnapping()
    {
        LodController lod;
        lod.setTargetMs(50.0);
        lod.setInteracting(true);
        // A renderer whose frame time is proportional to pixels / sample scale: 200 ms at full quality.
        double previous = lod.resolutionScale();
        double ms = 0.0;
        for (int i = 0; i < 30; ++i) {
            ms = 200.0 * lod.resolutionScale() * lod.resolutionScale() / lod.sampleScale();
            lod.frameFinished(ms);
            QVERIFY2(
                lod.resolutionScale() >= previous * 0.75 - 1e-9, "resolution dropped by more than 25% in one frame");
            previous = lod.resolutionScale();
        }
        QVERIFY2(std::abs(ms - 50.0) < 5.0, qPrintable(QString::number(ms)));
        QVERIFY(std::abs(lod.resolutionScale() - 0.5) < 0.05);
        lod.setInteracting(false);
        QCOMPARE(lod.resolutionScale(), 1.0);
    }

    void startsAtTheLevelTheLastFullFrameAllows()
    {
        LodController lod;
        lod.setTargetMs(50.0);
        lod.fullFrameFinished(800.0); // a big view: full quality costs 16 targets
        lod.setInteracting(true);
        QVERIFY2(std::abs(lod.resolutionScale() - 0.25) < 1e-9, qPrintable(QString::number(lod.resolutionScale())));
        QCOMPARE(lod.sampleScale(), 1.0);
        lod.fullFrameFinished(5.0); // frames while interacting are not full quality
        lod.setInteracting(false);
        QCOMPARE(lod.resolutionScale(), 1.0);

        // A level remembered from the last drag that the view can afford is kept...
        lod.fullFrameFinished(100.0);
        lod.setInteracting(true);
        QVERIFY(std::abs(lod.resolutionScale() - 0.25) < 1e-9);
        lod.setInteracting(false);
        // ...and one it cannot (the view grew) starts coarser; beyond the resolution floor, sampling coarsens.
        lod.fullFrameFinished(50.0 / (LodController::minResolution * LodController::minResolution) * 1.5);
        lod.setInteracting(true);
        QCOMPARE(lod.resolutionScale(), LodController::minResolution);
        QVERIFY(std::abs(lod.sampleScale() - 1.5) < 1e-9);

        // Without a full frame seen, a first interaction starts at full resolution and adapts from there.
        LodController fresh;
        fresh.setInteracting(true);
        QCOMPARE(fresh.resolutionScale(), 1.0);
    }

    void verySlowFramesAlsoCoarsenSampling()
    {
        LodController lod;
        lod.setInteracting(true);
        for (int i = 0; i < 40; ++i)
            lod.frameFinished(5000.0);
        QCOMPARE(lod.resolutionScale(), LodController::minResolution);
        QCOMPARE(lod.sampleScale(), LodController::maxSampleScale);
        for (int i = 0; i < 40; ++i)
            lod.frameFinished(1.0);
        QCOMPARE(lod.resolutionScale(), 1.0);
        QCOMPARE(lod.sampleScale(), 1.0);
    }
};

QTEST_APPLESS_MAIN(TestLodController)
#include "tst_lodcontroller.moc"
