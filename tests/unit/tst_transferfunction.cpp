// SPDX-License-Identifier: MIT
#include "core/tf/transferfunction.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

using namespace palpate;

namespace {

// JSON written with single quotes, to keep the test data readable without raw strings (which moc misreads).
QByteArray q(const char *text)
{
    return QByteArray(text).replace('\'', '"');
}

TransferFunction sampleTf()
{
    TransferFunction tf;
    tf.setPoints({
        { -1000.0, glm::vec3(0.0f, 0.0f, 0.0f), 0.0 },
        { 0.125, glm::vec3(0.1f, 0.2f, 0.3f), 0.003 }, // not exactly representable in short decimal floats
        { 400.5, glm::vec3(1.0f / 3.0f, 0.7f, 0.9f), 0.42 },
        { 3071.0, glm::vec3(1.0f), 1.0 },
    });
    tf.setStiffnessCurve({ { -1000.0, 0.0 }, { 300.0, 1.0 }, { 40.0, 1.0 / 7.0 } });
    return tf;
}

} // namespace

class TstTransferFunction : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void emptyIsTransparent()
    {
        TransferFunction tf;
        QCOMPARE(tf.sample(0.0), glm::vec4(0.0f));
        QCOMPARE(tf.sample(1e9), glm::vec4(0.0f));
        QCOMPARE(tf.sampleStiffness(100.0), 0.0);
        QCOMPARE(tf.bake(0, 1, 3).size(), std::size_t(3));
    }

    void onePointIsConstant()
    {
        TransferFunction tf;
        tf.addPoint({ 10.0, glm::vec3(0.5f, 0.25f, 1.0f), 0.3 });
        for (double v : { -100.0, 10.0, 1000.0 }) {
            const glm::vec4 s = tf.sample(v);
            QCOMPARE(s.r, 0.5f);
            QCOMPARE(s.g, 0.25f);
            QCOMPARE(s.b, 1.0f);
            QCOMPARE(s.a, 0.3f);
        }
    }

    void stepAtEqualValues()
    {
        TransferFunction tf;
        tf.setPoints({ { 0.0, glm::vec3(0.0f), 0.0 }, { 5.0, glm::vec3(0.0f), 0.0 }, { 5.0, glm::vec3(1.0f), 1.0 },
            { 10.0, glm::vec3(1.0f), 1.0 } });
        QCOMPARE(tf.sample(4.999).a, 0.0f);
        QCOMPARE(tf.sample(5.001).a, 1.0f);
        QCOMPARE(tf.sample(7.0).r, 1.0f);
    }

    void linearBetweenPoints()
    {
        TransferFunction tf;
        tf.setPoints({ { 100.0, glm::vec3(1.0f, 0.0f, 0.0f), 1.0 }, { 0.0, glm::vec3(0.0f, 0.0f, 1.0f), 0.0 } });
        QCOMPARE(tf.points().front().value, 0.0); // sorted
        const glm::vec4 s = tf.sample(25.0);
        QVERIFY(qAbs(s.r - 0.25f) < 1e-6f);
        QVERIFY(qAbs(s.b - 0.75f) < 1e-6f);
        QVERIFY(qAbs(s.a - 0.25f) < 1e-6f);
        const auto baked = tf.bake(0.0, 100.0, 5);
        QCOMPARE(baked.size(), std::size_t(5));
        QVERIFY(qAbs(baked[2].a - 0.5f) < 1e-6f);
    }

    void clampsOutsideRange()
    {
        const TransferFunction tf = sampleTf();
        QCOMPARE(tf.sample(-5000.0), tf.sample(-1000.0));
        QCOMPARE(tf.sample(1e6), tf.sample(3071.0));
        QCOMPARE(tf.sample(1e6).a, 1.0f);
        QCOMPARE(tf.sampleStiffness(-4000.0), 0.0);
        QCOMPARE(tf.sampleStiffness(2000.0), 1.0);
        QVERIFY(tf.sampleStiffness(170.0) > 1.0 / 7.0 && tf.sampleStiffness(170.0) < 1.0);
    }

    void editsBumpRevision()
    {
        TransferFunction tf = sampleTf();
        const auto r0 = tf.revision();
        const int i = tf.addPoint({ 50.0, glm::vec3(0.5f), 0.1 });
        QCOMPARE(i, 2);
        QVERIFY(tf.revision() != r0);
        const auto r1 = tf.revision();
        tf.removePoint(i);
        QVERIFY(tf.revision() != r1);
        QVERIFY(tf == sampleTf());
    }

    void jsonRoundTripIsExact()
    {
        const TransferFunction tf = sampleTf();
        QString error;
        const auto back = TransferFunction::fromJson(tf.toJson(), &error);
        QVERIFY2(back.has_value(), qPrintable(error));
        QVERIFY(*back == tf);
        QCOMPARE(back->points()[2].color.r, 1.0f / 3.0f);
        QCOMPARE(back->stiffnessCurve()[1].stiffness, 1.0 / 7.0);

        const auto empty = TransferFunction::fromJson(TransferFunction().toJson(), &error);
        QVERIFY(empty.has_value());
        QVERIFY(empty->points().empty());
    }

    void malformedJsonGivesClearError_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("mentions");
        const QByteArray head = q("'format': 'palpate-transfer-function', 'version': 1");
        QTest::newRow("truncated") << (q("{'format': 'palpate-transfer-")) << QString("not valid JSON");
        QTest::newRow("array at top") << QByteArray("[1, 2]") << QString("top level");
        QTest::newRow("no format") << (q("{'version': 1, 'points': []}")) << QString("format");
        QTest::newRow("future version") << "{" + head.left(head.size() - 1) + "7, \"points\": []}"
                                        << QString("version 7");
        QTest::newRow("no points") << "{" + head + "}" << QString("points");
        QTest::newRow("opacity range") << "{" + head + q(", 'points': [{'value': 1, 'color': [0,0,0], 'opacity': 2}]}")
                                       << QString("points[0].opacity");
        QTest::newRow("short colour") << "{" + head + q(", 'points': [{'value': 1, 'color': [0,0], 'opacity': 0}]}")
                                      << QString("points[0].color");
        QTest::newRow("string value") << "{" + head + q(", 'points': [{'value': '1', 'color': [0,0,0], 'opacity': 0}]}")
                                      << QString("points[0].value");
        QTest::newRow("bad stiffness") << "{" + head
                + q(", 'points': [], 'stiffness': [{'value': 0, 'stiffness': -1}]}")
                                       << QString("stiffness[0].stiffness");
    }

    void malformedJsonGivesClearError()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, mentions);
        QString error;
        QVERIFY(!TransferFunction::fromJson(json, &error).has_value());
        QVERIFY2(error.contains(mentions), qPrintable(error));
    }

    void fileRoundTripAndMalformedFileKeepsCurrent()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString path = dir.filePath(QStringLiteral("tf.json"));
        TransferFunction current = sampleTf();
        QString error;
        QVERIFY2(current.saveToFile(path, &error), qPrintable(error));
        auto loaded = TransferFunction::loadFromFile(path, &error);
        QVERIFY2(loaded.has_value(), qPrintable(error));
        QVERIFY(*loaded == current);

        const QString bad = dir.filePath(QStringLiteral("bad.json"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(q("{'format': 'palpate-transfer-function', 'version': 1, 'points': [{'value': 0}]}"));
        f.close();
        const TransferFunction before = current;
        if (auto tf = TransferFunction::loadFromFile(bad, &error))
            current = *tf;
        QVERIFY(current == before);
        QVERIFY2(error.contains(bad) && error.contains(QStringLiteral("opacity")), qPrintable(error));

        QVERIFY(!TransferFunction::loadFromFile(dir.filePath(QStringLiteral("missing.json")), &error));
        QVERIFY2(error.contains(QStringLiteral("missing.json")), qPrintable(error));
        QVERIFY(!current.saveToFile(dir.filePath(QStringLiteral("no/such/dir/tf.json")), &error));
        QVERIFY(!error.isEmpty());
    }

    void defaultRampCoversPercentiles()
    {
        Histogram h;
        h.lo = 0.0;
        h.hi = 100.0;
        h.counts.assign(100, 10);
        const TransferFunction tf = TransferFunction::defaultRamp(h);
        QVERIFY(tf.points().size() >= 2);
        QVERIFY(qAbs(tf.points().front().value - 2.0) < 1e-9);
        QVERIFY(qAbs(tf.points().back().value - 98.0) < 1e-9);
        QCOMPARE(tf.sample(0.0).a, 0.0f);
        QVERIFY(tf.sample(98.0).a > 0.5f);

        const TransferFunction degenerate = TransferFunction::defaultRamp(Histogram {});
        QVERIFY(degenerate.points().back().value > degenerate.points().front().value);
    }
};

QTEST_GUILESS_MAIN(TstTransferFunction)
#include "tst_transferfunction.moc"
