// SPDX-License-Identifier: MIT
// Which transfer function a freshly opened volume gets: the named preset, the file's window, CT's preset, or the
// percentile ramp — each decision checked on a volume built to take that branch.
#include "core/phantom/shepplogan.h"
#include "core/tf/initialtransferfunction.h"
#include "core/tf/tfpresets.h"

#include <QtTest>

using namespace palpate;

namespace {

VolumePtr rampVolume(double lo, double hi)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(16);
    VolumePtr v = Volume::create(g, VoxelType::Int16);
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 16; ++j)
            for (int i = 0; i < 16; ++i)
                v->setValue(i, j, k, lo + (hi - lo) * (i + 16 * j + 256 * k) / 4095.0);
    return v;
}

} // namespace

class TestInitialTransferFunction : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void phantomUsesItsPreset()
    {
        VolumePtr v = sheppLogan3D(24);
        QVERIFY(v);
        const auto preset = TfPresets::load(QStringLiteral("phantom-shepp-logan"), v->histogram());
        QVERIFY(preset);
        QCOMPARE(initialTransferFunction(*v), *preset);
        // The small 50 HU ellipsoids are the most opaque soft structure, the brain nearly clear.
        QVERIFY(preset->sample(50).a > 10 * preset->sample(30).a);
    }

    void dicomWindowBecomesTheRamp()
    {
        VolumePtr v = rampVolume(-1000, 1000);
        v->metadata.insert(QStringLiteral("Modality"), QStringLiteral("CT"));
        v->metadata.insert(QStringLiteral("WindowCenter"), QStringLiteral("40\\300"));
        v->metadata.insert(QStringLiteral("WindowWidth"), QStringLiteral("400\\1500"));
        const TransferFunction tf = initialTransferFunction(*v);
        QCOMPARE(tf, windowRamp(-160, 240));
        QCOMPARE(tf.sample(-161).a, 0.0f);
        QVERIFY(tf.sample(240).a > 0.5f);
    }

    void ctWithoutWindowUsesSoftTissue()
    {
        VolumePtr v = rampVolume(-1024, 2000);
        v->metadata.insert(QStringLiteral("modality"), QStringLiteral("CT")); // lowercase as the RAW readers write it
        QCOMPARE(initialTransferFunction(*v), *TfPresets::load(QStringLiteral("ct-soft-tissue"), v->histogram()));
    }

    void firstChoiceShowingNothingFallsBackToTheRamp_data()
    {
        QTest::addColumn<double>("lo");
        QTest::addColumn<double>("hi");
        QTest::addColumn<QString>("window");
        QTest::addColumn<QString>("named");
        QTest::newRow("CT of air and lung, soft-tissue preset")
            << -1024.0 << -700.0 << QString() << QStringLiteral("soft-tissue");
        QTest::newRow("a window beside the data")
            << 0.0 << 1000.0 << QStringLiteral("3000") << QStringLiteral("display window");
    }
    void firstChoiceShowingNothingFallsBackToTheRamp()
    {
        QFETCH(double, lo);
        QFETCH(double, hi);
        QFETCH(QString, window);
        QFETCH(QString, named);
        VolumePtr v = rampVolume(lo, hi);
        v->metadata.insert(QStringLiteral("Modality"), QStringLiteral("CT"));
        if (!window.isEmpty()) {
            v->metadata.insert(QStringLiteral("WindowCenter"), window);
            v->metadata.insert(QStringLiteral("WindowWidth"), QStringLiteral("400"));
        }
        const InitialTransferFunction chosen = chooseInitialTransferFunction(*v);
        QCOMPARE(chosen.tf, TransferFunction::defaultRamp(v->histogram()));
        QCOMPARE(initialTransferFunction(*v), chosen.tf);
        QVERIFY2(chosen.fallbackNote.contains(named), qPrintable(chosen.fallbackNote));
        QVERIFY(visibleFraction(chosen.tf, v->histogram()) > 0.5);
    }

    void presetThatShowsTheDataSaysNothing()
    {
        VolumePtr v = rampVolume(-1024, 2000);
        v->metadata.insert(QStringLiteral("Modality"), QStringLiteral("CT"));
        const InitialTransferFunction chosen = chooseInitialTransferFunction(*v);
        QVERIFY(chosen.fallbackNote.isEmpty());
        QVERIFY(visibleFraction(chosen.tf, v->histogram()) >= kMinVisibleFraction);
        VolumePtr phantom = sheppLogan3D(24);
        QVERIFY(chooseInitialTransferFunction(*phantom).fallbackNote.isEmpty());
    }

    void otherwisePercentileRamp()
    {
        VolumePtr v = rampVolume(0, 1000);
        const TransferFunction tf = initialTransferFunction(*v);
        QCOMPARE(tf, TransferFunction::defaultRamp(v->histogram()));
        QVERIFY(tf.points().front().value > 10 && tf.points().front().value < 40); // ~2nd percentile
        QVERIFY(tf.points().back().value > 960 && tf.points().back().value < 990); // ~98th percentile
    }

    void unknownPresetFallsBack()
    {
        VolumePtr v = rampVolume(0, 1000);
        v->metadata.insert(QStringLiteral("DefaultTransferFunction"), QStringLiteral("no-such-preset"));
        QCOMPARE(initialTransferFunction(*v), TransferFunction::defaultRamp(v->histogram()));
    }
};

QTEST_GUILESS_MAIN(TestInitialTransferFunction)
#include "tst_initialtransferfunction.moc"
