// SPDX-License-Identifier: MIT
#include "core/tf/tfpresets.h"

#include <QDir>
#include <QTest>

using namespace palpate;

class TstTfPresets : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void listsAllPresets()
    {
        const auto presets = TfPresets::list();
        QStringList ids;
        for (const auto &p : presets) {
            ids << p.id;
            QVERIFY2(!p.name.isEmpty(), qPrintable(p.id));
        }
        QCOMPARE(ids.front(), QLatin1String(TfPresets::kAutomaticId));
        for (const char *id : { "ct-bone", "ct-soft-tissue", "ct-lung", "ct-angiography", "mr-default", "mr-t1-brain" })
            QVERIFY2(ids.contains(QLatin1String(id)), id);
    }

    void everyPresetFileLoads()
    {
        // Read the source files too, so a preset that is on disk but not embedded is noticed.
        const QDir dir(QStringLiteral(PALPATE_SOURCE_DIR "/resources/presets"));
        const QStringList files = dir.entryList({ QStringLiteral("*.json") }, QDir::Files);
        QVERIFY(files.size() >= 6);
        for (const QString &file : files) {
            QString error;
            const auto fromDisk = TransferFunction::loadFromFile(dir.filePath(file), &error);
            QVERIFY2(fromDisk.has_value(), qPrintable(error));
            QVERIFY2(fromDisk->points().size() >= 2, qPrintable(file));
            const auto embedded = TfPresets::load(file.chopped(5), Histogram {}, &error);
            QVERIFY2(embedded.has_value(), qPrintable(error));
            QVERIFY2(*embedded == *fromDisk, qPrintable(file));
        }
    }

    void ctPresetsMakeBoneRigid()
    {
        for (const char *id : { "ct-bone", "ct-soft-tissue", "ct-lung", "ct-angiography" }) {
            const auto tf = TfPresets::load(QLatin1String(id), Histogram {});
            QVERIFY(tf.has_value());
            QVERIFY2(!tf->stiffnessCurve().empty(), id);
            QCOMPARE(tf->sampleStiffness(300.0), 1.0);
            QCOMPARE(tf->sampleStiffness(1500.0), 1.0);
            QVERIFY2(tf->sampleStiffness(0.0) < 0.5, id); // soft tissue deforms
            QVERIFY2(tf->sampleStiffness(-1000.0) < tf->sampleStiffness(40.0), id);
        }
        const auto bone = TfPresets::load(QStringLiteral("ct-bone"), Histogram {});
        QCOMPARE(bone->sample(0.0).a, 0.0f); // soft tissue hidden
        QVERIFY(bone->sample(1000.0).a > 0.5f);
    }

    void automaticUsesHistogram()
    {
        Histogram h;
        h.lo = -1000.0;
        h.hi = 1000.0;
        h.counts.assign(200, 5);
        const auto tf = TfPresets::load(QLatin1String(TfPresets::kAutomaticId), h);
        QVERIFY(tf.has_value());
        QVERIFY(*tf == TransferFunction::defaultRamp(h));
    }

    void unknownPresetIsAnError()
    {
        QString error;
        QVERIFY(!TfPresets::load(QStringLiteral("ct-nothing"), Histogram {}, &error));
        QVERIFY2(error.contains(QStringLiteral("ct-nothing")), qPrintable(error));
        QVERIFY(!TfPresets::load(QStringLiteral("../ct-bone"), Histogram {}, &error));
    }
};

QTEST_GUILESS_MAIN(TstTfPresets)
#include "tst_tfpresets.moc"
