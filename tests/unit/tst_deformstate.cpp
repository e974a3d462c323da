// SPDX-License-Identifier: MIT
// The native deformation state file: exact round trip, refusal of another volume's state, of corrupt and of
// truncated files, with the current deformation kept.
#include "core/deform/deformationengine.h"
#include "core/deform/deformationstatefile.h"

#include <QFile>
#include <QTemporaryDir>
#include <QTest>

#include <cstring>

using namespace palpate;

namespace {

VolumeGeometry obliqueGeometry()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(40, 32, 24);
    g.spacing = glm::dvec3(0.7, 0.9, 1.3);
    g.origin = glm::dvec3(-12.25, 30.125, -7.0 / 3.0);
    const double c = std::cos(0.3), s = std::sin(0.3);
    g.direction = glm::dmat3(glm::dvec3(c, s, 0.0), glm::dvec3(-s, c, 0.0), glm::dvec3(0.0, 0.0, 1.0));
    return g;
}

DeformationEngine deformedEngine()
{
    ChainMailParams p;
    p.limits(TissueClass::Soft) = LinkLimits { 0.12, 0.09, 0.07 };
    p.limits(TissueClass::Void) = LinkLimits { 0.2, 1.5, 0.05 };
    p.relaxIterations = 2;
    p.settleIterations = 5;
    DeformationEngine e(obliqueGeometry(), 20, p);
    e.grab(glm::dvec3(14.0, 15.0, 16.0), 6.0, glm::dvec3(2.5, -1.25, 0.3));
    e.push(glm::dvec3(20.0, 12.0, 14.0), 3.0);
    e.grab(glm::dvec3(10.0, 20.0, 12.0), 5.0, glm::dvec3(-1.0 / 3.0, 0.7, 1.1));
    return e;
}

bool bitIdentical(const DisplacementField &a, const DisplacementField &b)
{
    return a.nodes() == b.nodes() && a.values().size() == b.values().size()
        && std::memcmp(a.values().data(), b.values().data(), a.values().size() * sizeof(glm::vec3)) == 0;
}

} // namespace

class TestDeformState : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void roundTripIsExact()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("state.nrrd"));
        const DeformationEngine e = deformedEngine();
        QVERIFY(!e.field().isZero());
        QString err;
        QVERIFY2(DeformationStateFile::save(path, e.state(), &err), qPrintable(err));
        const std::optional<DeformationState> s = DeformationStateFile::load(path, &err);
        QVERIFY2(s, qPrintable(err));
        QVERIFY(bitIdentical(s->field, e.field()));
        QCOMPARE(s->field.boxSizeMm(), e.field().boxSizeMm());
        QVERIFY(s->params == e.params());
        QVERIFY(s->strokes == e.strokes());
        QCOMPARE(s->strokes.size(), 3);
        QCOMPARE(s->volume.dims, e.volumeGeometry().dims);
        QCOMPARE(s->volume.spacing, e.volumeGeometry().spacing);
        QCOMPARE(s->volume.origin, e.volumeGeometry().origin);
        QVERIFY(s->volume.direction == e.volumeGeometry().direction);

        // Loading into a fresh engine on the same volume reproduces the deformation exactly.
        DeformationEngine other(obliqueGeometry(), 8);
        QVERIFY2(DeformationStateFile::loadInto(other, path, &err), qPrintable(err));
        QVERIFY(bitIdentical(other.field(), e.field()));
        QVERIFY(other.params() == e.params());
        QVERIFY(other.maxConstraintViolationMm() <= 1e-4);

        // The file is what DESIGN.md promises a reader: gzip NRRD, LPS, vector axis first.
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray head = f.read(2048);
        QVERIFY(head.startsWith("NRRD000"));
        QVERIFY(head.contains("space: left-posterior-superior"));
        QVERIFY(head.contains("kinds: vector domain domain domain"));
        QVERIFY(head.contains("encoding: gzip"));
        QVERIFY(head.contains("chainmail_compression:=0.12"));
    }

    void refusesAnotherVolume()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("state.nrrd"));
        QString err;
        QVERIFY(DeformationStateFile::save(path, deformedEngine().state(), &err));
        VolumeGeometry g = obliqueGeometry();
        g.dims.x += 1;
        DeformationEngine e(g, 16);
        e.grab(glm::dvec3(10.0), 5.0, glm::dvec3(1.0, 0.0, 0.0));
        const DisplacementField before = e.field();
        QVERIFY(!DeformationStateFile::loadInto(e, path, &err));
        qInfo("refusal: %s", qPrintable(err));
        QVERIFY(err.contains(QLatin1String("made for a volume of 40x32x24")));
        QVERIFY(err.contains(path));
        QVERIFY(bitIdentical(e.field(), before));
        QCOMPARE(e.strokes().size(), 1);
    }

    void refusesCorruptAndTruncatedFiles()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("state.nrrd"));
        QString err;
        QVERIFY(DeformationStateFile::save(path, deformedEngine().state(), &err));
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray good = f.readAll();
        f.close();
        const qsizetype dataAt = good.indexOf("\n\n") + 2;
        QVERIFY(dataAt > 2 && dataAt < good.size() - 64);

        struct Case
        {
            const char *name;
            QByteArray bytes;
        };
        QByteArray flipped = good;
        flipped[dataAt + (good.size() - dataAt) / 2] = char(flipped[dataAt + (good.size() - dataAt) / 2] ^ 0x5a);
        QByteArray badKey = good;
        badKey.replace("chainmail_shear:=0.07", "chainmail_shear:=0.0x");
        QByteArray badCrc = good;
        const qsizetype crcAt = badCrc.indexOf("field_crc32:=") + 13;
        badCrc[crcAt] = badCrc[crcAt] == '1' ? '2' : '1';
        const Case cases[] = {
            { "truncated in the data", good.left(dataAt + (good.size() - dataAt) / 2) },
            { "truncated in the header", good.left(dataAt / 2) },
            { "a flipped data byte", flipped },
            { "a damaged key", badKey },
            { "a wrong checksum", badCrc },
            { "empty", QByteArray() },
            { "not NRRD", QByteArray("P6\n4 4\n255\n") + QByteArray(48, 'x') },
        };
        for (const Case &c : cases) {
            const QString bad = dir.filePath(QStringLiteral("bad.nrrd"));
            QFile out(bad);
            QVERIFY(out.open(QIODevice::WriteOnly | QIODevice::Truncate));
            out.write(c.bytes);
            out.close();
            DeformationEngine e(obliqueGeometry(), 20);
            e.grab(glm::dvec3(12.0), 4.0, glm::dvec3(0.0, 1.0, 0.0));
            const DisplacementField before = e.field();
            err.clear();
            QVERIFY2(!DeformationStateFile::loadInto(e, bad, &err), c.name);
            qInfo("%s: %s", c.name, qPrintable(err));
            QVERIFY(err.startsWith(bad));
            QVERIFY(bitIdentical(e.field(), before));
        }
        QVERIFY(!DeformationStateFile::load(dir.filePath(QStringLiteral("missing.nrrd")), &err));
    }

    void saveFailureLeavesTheOldFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("state.nrrd"));
        QString err;
        QVERIFY(DeformationStateFile::save(path, deformedEngine().state(), &err));
        QVERIFY(!DeformationStateFile::save(
            dir.filePath(QStringLiteral("no/such/dir/state.nrrd")), deformedEngine().state(), &err));
        QVERIFY(err.contains(QLatin1String("no/such/dir")));
        QVERIFY(DeformationStateFile::load(path, &err));
    }
};

QTEST_GUILESS_MAIN(TestDeformState)
#include "tst_deformstate.moc"
