// SPDX-License-Identifier: MIT
// The `.palpate` session: every field round-trips exactly through JSON and through the file with relative
// paths; malformed sessions are refused with a reason that names the field.
#include "core/session/sessionfile.h"

#include "core/deform/deformationstatefile.h"

#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QtTest>

using namespace palpate;

namespace {

Session richSession()
{
    Session s;
    s.volumeSource = QStringLiteral("/data/ct/head_256x256x128_int16.raw");
    s.loadOptions.raw.dims = glm::ivec3(256, 256, 128);
    s.loadOptions.raw.type = VoxelType::Int16;
    s.loadOptions.raw.bigEndian = true;
    s.loadOptions.raw.headerSkip = 1024;
    s.loadOptions.raw.spacing = glm::dvec3(0.488281, 0.488281, 1.25);
    s.loadOptions.seriesId = QStringLiteral("1.2.840.113619.2.1.99|ct");
    TransferFunction tf;
    tf.setPoints({ { -1000.0, { 0.0f, 0.0f, 0.0f }, 0.0 }, { 40.1, { 0.9f, 0.3f, 0.1f }, 0.123456789 },
        { 1200.0, { 1.0f, 1.0f, 0.95f }, 0.8 } });
    tf.setStiffnessCurve({ { -100.0, 0.1 }, { 300.0, 1.0 } });
    s.transferFunction = tf;
    s.camera.position = { 1.0 / 3.0, -250.125, 17.0 };
    s.camera.focalPoint = { 0.1, 0.2, 0.3 };
    s.camera.viewUp = { 0.0, 0.0, 1.0 };
    s.camera.viewAngleDeg = 33.3;
    s.camera.orthographic = true;
    s.camera.parallelScale = 123.456;
    RenderSettings &r = s.renderSettings;
    r.blendMode = BlendMode::Isosurface;
    r.isoValue = 312.5;
    r.shading = true;
    r.material = { 0.1f, 0.6f, 0.45f, 33.0f };
    r.jitter = true;
    r.emptySpaceSkipping = false;
    r.sampleDistance = 0.37;
    r.opacityUnitDistance = 2.5;
    r.crop = { true, { 0.1, 0.2, 0.3 }, { 0.9, 0.8, 0.7 } };
    r.clip = { true, { 10.0, -20.0, 30.0 }, { 0.0, 0.6, 0.8 } };
    r.targetFrameMs = 33.0;
    r.inverseIterations = 5;
    r.background = { 0.1f, 0.2f, 0.3f };
    s.deformationFile = QStringLiteral("/data/ct/head.deformation.nrrd");
    s.crosshair = glm::dvec3(-12.25, 40.5, 99.0);
    s.windowGeometry = QByteArray("\x01\xd9\xd0\xcb\x00\x03", 6);
    s.windowState = QByteArray(300, '\x7f');
    s.maximisedView = 2;
    s.layout = QStringLiteral("3d-column");
    return s;
}

} // namespace

class TestSession : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void jsonRoundTripIsExact()
    {
        const Session s = richSession();
        QString error;
        const std::optional<Session> back = Session::fromJson(s.toJson(), &error);
        QVERIFY2(back, qPrintable(error));
        QVERIFY(back->transferFunction == s.transferFunction);
        QVERIFY(back->camera == s.camera);
        QVERIFY(back->renderSettings == s.renderSettings);
        QCOMPARE(back->windowState, s.windowState);
        QVERIFY(*back == s);

        Session minimal;
        minimal.volumeSource = QStringLiteral("phantom:shell:64");
        const auto m = Session::fromJson(minimal.toJson(), &error);
        QVERIFY2(m, qPrintable(error));
        QVERIFY(*m == minimal);
        QVERIFY(!m->loadOptions.raw.dims && !m->crosshair && m->deformationFile.isEmpty());
        QVERIFY(!minimal.toJson().contains("\"layout\""));
        QVERIFY(s.toJson().contains("\"layout\": \"3d-column\""));
    }

    void fileUsesRelativePaths()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("data")));
        Session s = richSession();
        s.volumeSource = dir.filePath(QStringLiteral("data/vol.nrrd"));
        const QString path = dir.filePath(QStringLiteral("case.palpate"));
        DeformationState state;
        state.volume.dims = glm::ivec3(10, 12, 14);
        state.field = DisplacementField(glm::ivec3(5, 6, 7), state.volume.boxSizeMm());
        state.field.set(17, glm::vec3(0.1f, -2.0f / 3.0f, 1e-7f));
        QString error;
        QVERIFY2(SessionFile::save(path, s, &state, &error), qPrintable(error));

        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        QCOMPARE(root.value(QStringLiteral("volume")).toObject().value(QStringLiteral("source")).toString(),
            QStringLiteral("data/vol.nrrd"));
        QCOMPARE(root.value(QStringLiteral("deformation")).toString(), QStringLiteral("case.deformation.nrrd"));

        const auto back = SessionFile::load(path, &error);
        QVERIFY2(back, qPrintable(error));
        QCOMPARE(back->volumeSource, QDir::cleanPath(s.volumeSource));
        QCOMPARE(back->deformationFile, QDir::cleanPath(dir.filePath(QStringLiteral("case.deformation.nrrd"))));
        const auto loadedState = DeformationStateFile::load(back->deformationFile, &error);
        QVERIFY2(loadedState, qPrintable(error));
        QVERIFY(loadedState->field == state.field);

        // Phantom sources are not paths.
        s.volumeSource = QStringLiteral("phantom:shepp-logan");
        QVERIFY(SessionFile::save(path, s, nullptr, &error));
        QCOMPARE(SessionFile::load(path, &error)->volumeSource, QStringLiteral("phantom:shepp-logan"));
    }

    void malformedSessionsAreRefused_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<QString>("reason");
        QTest::newRow("not json") << QByteArray("{\"format\": ") << QStringLiteral("not JSON");
        QTest::newRow("array") << QByteArray("[1, 2]") << QStringLiteral("top level");
        QTest::newRow("other format") << QByteArray(R"({"format": "palpate-transfer-function", "version": 1})")
                                      << QStringLiteral("not a Palpate session");
        QTest::newRow("future version") << QByteArray(R"({"format": "palpate-session", "version": 99})")
                                        << QStringLiteral("version 99");
        QTest::newRow("no volume") << QByteArray(R"({"format": "palpate-session", "version": 1})")
                                   << QStringLiteral("volume is missing");
        const QByteArray head = R"({"format": "palpate-session", "version": 1, "volume": {"source": "a.nrrd")";
        const QByteArray tf
            = R"("transferFunction": {"format": "palpate-transfer-function", "version": 1, "points": []})";
        QTest::newRow("bad dims") << head + R"(, "raw": {"dims": [1, -2, 3]}}, )" + tf + "}"
                                  << QStringLiteral("volume.raw.dims");
        QTest::newRow("bad type") << head + R"(, "raw": {"type": "complex128"}}, )" + tf + "}"
                                  << QStringLiteral("volume.raw.type");
        QTest::newRow("camera shape") << head + R"(}, "camera": {"position": [1, 2]}, )" + tf + "}"
                                      << QStringLiteral("camera.position");
        QTest::newRow("blend") << head + R"(}, "renderSettings": {"blendMode": "xray"}, )" + tf + "}"
                               << QStringLiteral("blendMode");
        QTest::newRow("iterations") << head + R"(}, "renderSettings": {"inverseIterations": 1.5}, )" + tf + "}"
                                    << QStringLiteral("inverseIterations");
        QTest::newRow("window base64") << head + R"(}, "window": {"state": "@@@"}, )" + tf + "}"
                                       << QStringLiteral("window.state");
        QTest::newRow("layout not a name")
            << head + R"(}, "window": {"layout": 3}, )" + tf + "}" << QStringLiteral("window.layout must be a string");
        QTest::newRow("no tf") << head + "}}" << QStringLiteral("transferFunction is missing");
        QTest::newRow("bad tf") << head + R"(}, "transferFunction": {"format": "x"}})"
                                << QStringLiteral("transferFunction:");
        QTest::newRow("float beyond range") << head + R"(}, "renderSettings": {"material": {"ambient": 1e300}}, )" + tf
                + "}" << QStringLiteral("renderSettings.material.ambient is out of range");
        QTest::newRow("background beyond float") << head + R"(}, "renderSettings": {"background": [1e300, 0, 0]}, )"
                + tf + "}" << QStringLiteral("renderSettings.background");
        QTest::newRow("endless frame") << head + R"(}, "renderSettings": {"sampleDistance": 1e-9}, )" + tf + "}"
                                       << QStringLiteral("sampleDistance");
        QTest::newRow("camera at its focus")
            << head + R"(}, "camera": {"position": [1, 2, 3], "focalPoint": [1, 2, 3]}, )" + tf + "}"
            << QStringLiteral("position and focalPoint must differ");
        QTest::newRow("up along the view") << head + R"(}, "camera": {"position": [0, 0, 5], "viewUp": [0, 0, 2]}, )"
                + tf + "}" << QStringLiteral("viewUp must cross");
        QTest::newRow("view angle") << head + R"(}, "camera": {"viewAngleDeg": 180}, )" + tf + "}"
                                    << QStringLiteral("viewAngleDeg");
        QTest::newRow("crosshair") << head + R"(}, "crosshair": "here", )" + tf + "}" << QStringLiteral("crosshair");
    }

    void malformedSessionsAreRefused()
    {
        QFETCH(QByteArray, json);
        QFETCH(QString, reason);
        QString error;
        QVERIFY(!Session::fromJson(json, &error));
        QVERIFY2(error.contains(reason), qPrintable(error));
    }

    void fileErrorsNameThePath()
    {
        QTemporaryDir dir;
        QString error;
        const QString missing = dir.filePath(QStringLiteral("none.palpate"));
        QVERIFY(!SessionFile::load(missing, &error));
        QVERIFY(error.contains(missing));
        const QString bad = dir.filePath(QStringLiteral("bad.palpate"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{}");
        f.close();
        QVERIFY(!SessionFile::load(bad, &error));
        QVERIFY(error.startsWith(bad));
        QVERIFY(
            !SessionFile::save(dir.filePath(QStringLiteral("no/such/dir/x.palpate")), richSession(), nullptr, &error));
        QVERIFY(error.contains(QStringLiteral("x.palpate")));
    }
};

QTEST_GUILESS_MAIN(TestSession)
#include "tst_session.moc"
