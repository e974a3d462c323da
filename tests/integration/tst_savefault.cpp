// SPDX-License-Identifier: MIT
// Every save path under real file-system faults: a full disk (a 64 KiB tmpfs filled to the last page), a read-only
// directory and a missing directory. Each save must fail with the path and a reason in words, leave an existing
// file byte for byte as it was, and leave no temporary file behind.
//
// Root ignores permission bits, so as root the faults are real mounts (tmpfs, remounted read-only); without root
// the full disk is skipped (it needs a mount) and the read-only directory is a chmod 0555 folder.
#include "common/savefaultfixtures.h"
#include "core/deform/deformationengine.h"
#include "core/deform/deformationexport.h"
#include "core/deform/deformationstatefile.h"
#include "core/io/rawwriter.h"
#include "core/io/volumewriter.h"
#include "core/session/sessionfile.h"
#include "core/tf/transferfunction.h"

#include <QDir>
#include <QFile>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <functional>

using namespace palpate;
using palpate::test::fillUp;
using palpate::test::TinyTmpfs;

namespace {

using Saver = std::function<bool(const QString &path, QString *error)>;

struct SaveCase
{
    const char *name;
    QString fileName; // the extension picks the writer
    Saver save;
};

VolumeGeometry smallGeometry()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(24, 20, 16);
    g.spacing = glm::dvec3(1.0, 1.1, 1.5);
    g.origin = glm::dvec3(-5.0, 3.0, 7.0);
    return g;
}

VolumePtr smallVolume()
{
    VolumePtr v = Volume::create(smallGeometry(), VoxelType::Int16);
    for (int k = 0; k < 16; ++k)
        for (int j = 0; j < 20; ++j)
            for (int i = 0; i < 24; ++i)
                v->setValue(i, j, k, (i * 37 + j * 11 + k * 5) % 1000); // poorly compressible
    v->markModified();
    return v;
}

std::vector<SaveCase> saveCases()
{
    static const VolumePtr volume = smallVolume();
    static const DeformationState state = [] {
        DeformationEngine e(smallGeometry(), 12);
        e.grab(glm::dvec3(12.0, 11.0, 12.0), 8.0, glm::dvec3(2.0, -1.0, 0.5));
        return e.state();
    }();
    static const InverseDisplacement inverse
        = InverseDisplacement::compute(state.field, state.volume, glm::ivec3(12, 10, 8));
    static const TransferFunction tf = TransferFunction::defaultRamp(volume->histogram());
    static const Session session = [] {
        Session s;
        s.volumeSource = QStringLiteral("phantom:shepp-logan");
        s.transferFunction = tf;
        s.windowState = QByteArray(300, '\x5a');
        return s;
    }();
    auto exporter = [](const QString &path, QString *e) { return DeformationExport::write(path, inverse, e); };
    auto volumeSaver = [](const QString &path, QString *e) { return saveVolume(*volume, path, e); };
    auto rawSaver = [](RawHeaderKind kind) {
        return [kind](const QString &path, QString *e) {
            const WriteResult r = writeRawVolume(*volume, path, kind);
            *e = r.ok() ? QString() : r.message();
            return r.ok();
        };
    };
    return {
        { "deformation state", QStringLiteral("state.nrrd"),
            [](const QString &p, QString *e) { return DeformationStateFile::save(p, state, e); } },
        { "export .nrrd", QStringLiteral("field.nrrd"), exporter },
        { "export .mha", QStringLiteral("field.mha"), exporter },
        { "export .nii.gz", QStringLiteral("field.nii.gz"), exporter },
        { "session", QStringLiteral("work.palpate"),
            [](const QString &p, QString *e) { return SessionFile::save(p, session, &state, e); } },
        { "session without deformation", QStringLiteral("work.palpate"),
            [](const QString &p, QString *e) { return SessionFile::save(p, session, nullptr, e); } },
        { "transfer function", QStringLiteral("tf.json"),
            [](const QString &p, QString *e) { return tf.saveToFile(p, e); } },
        { "volume .nrrd", QStringLiteral("volume.nrrd"), volumeSaver },
        { "volume .nii.gz", QStringLiteral("volume.nii.gz"), volumeSaver },
        { "raw + .nhdr", QStringLiteral("volume.raw"), rawSaver(RawHeaderKind::Nhdr) },
        { "raw + .dat", QStringLiteral("volume.raw"), rawSaver(RawHeaderKind::VoreenDat) },
    };
}

// The existing files a save may replace: the target, for RAW the header beside it, for a session its state file.
QStringList targetsOf(const QString &dir, const QString &fileName)
{
    QStringList out { QDir(dir).filePath(fileName) };
    if (fileName.endsWith(u".palpate"))
        out << SessionFile::deformationPathFor(out.front());
    if (fileName.endsWith(u".raw")) {
        const QString base = QDir(dir).filePath(fileName.chopped(4));
        out << base + QStringLiteral(".nhdr") << base + QStringLiteral(".dat");
    }
    return out;
}

} // namespace

class TestSaveFault : public QObject
{
    Q_OBJECT

    static bool isRoot() { return test::runningAsRoot(); }

    // Puts an old version of every target in place (before the fault is armed).
    static QMap<QString, QByteArray> plantOldFiles(const QString &dir, const QString &fileName)
    {
        QMap<QString, QByteArray> old;
        for (const QString &t : targetsOf(dir, fileName)) {
            const QByteArray bytes = "an older file that must survive: " + t.toUtf8();
            QFile f(t);
            if (f.open(QIODevice::WriteOnly) && f.write(bytes) == bytes.size())
                old.insert(t, bytes);
        }
        return old;
    }

    // The save must fail, name the file, say why in words matching `reason`, and leave the old files and the
    // folder's listing as they were.
    static void expectFailureKeepsOld(
        const SaveCase &c, const QString &dir, const QMap<QString, QByteArray> &old, const QRegularExpression &reason)
    {
        const QStringList before = QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
        QString error;
        const QString path = QDir(dir).filePath(c.fileName);
        QVERIFY2(!c.save(path, &error), c.name);
        QVERIFY2(!error.isEmpty(), c.name);
        QVERIFY2(error.contains(QFileInfo(path).absolutePath()) || error.contains(path), qPrintable(error));
        QVERIFY2(error.contains(reason),
            qPrintable(QStringLiteral("%1: '%2' does not say why (expected /%3/)")
                           .arg(QLatin1String(c.name), error, reason.pattern())));
        for (auto it = old.begin(); it != old.end(); ++it)
            QVERIFY2(test::readFileBytes(it.key()) == it.value(),
                qPrintable(QStringLiteral("%1: %2 was changed").arg(QLatin1String(c.name), it.key())));
        const QStringList after = QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
        QVERIFY2(
            after == before, qPrintable(QStringLiteral("%1: left %2").arg(QLatin1String(c.name), after.join(u' '))));
    }

    static void addRows()
    {
        QTest::addColumn<int>("index");
        const std::vector<SaveCase> cases = saveCases();
        for (int i = 0; i < int(cases.size()); ++i)
            QTest::newRow(cases[std::size_t(i)].name) << i;
    }

private Q_SLOTS:
    void savesSucceedWithoutFault_data() { addRows(); }
    void savesSucceedWithoutFault()
    {
        // The control: each save works on a healthy folder and replaces an old file.
        QFETCH(int, index);
        const SaveCase c = saveCases()[std::size_t(index)];
        QTemporaryDir dir;
        const QMap<QString, QByteArray> old = plantOldFiles(dir.path(), c.fileName);
        QString error;
        QVERIFY2(c.save(dir.filePath(c.fileName), &error), qPrintable(error));
        QVERIFY(test::readFileBytes(dir.filePath(c.fileName)) != old.value(dir.filePath(c.fileName)));
    }

    void fullDisk_data() { addRows(); }
    void fullDisk()
    {
        QFETCH(int, index);
        const SaveCase c = saveCases()[std::size_t(index)];
        if (!isRoot())
            QSKIP("a full disk needs a tiny tmpfs, and mounting one needs root");
        QTemporaryDir dir;
        TinyTmpfs fs(dir.path(), "size=64k,mode=0755");
        if (!fs.mounted())
            QSKIP(qPrintable(QStringLiteral("cannot mount a tmpfs here (%1): no full-disk test").arg(fs.error())));
        const QMap<QString, QByteArray> old = plantOldFiles(dir.path(), c.fileName);
        QVERIFY(!old.isEmpty());
        QVERIFY(fillUp(dir.path()));
        expectFailureKeepsOld(c, dir.path(), old,
            QRegularExpression(QStringLiteral("space|full|quota"), QRegularExpression::CaseInsensitiveOption));
    }

    void readOnlyFolder_data() { addRows(); }
    void readOnlyFolder()
    {
        QFETCH(int, index);
        const SaveCase c = saveCases()[std::size_t(index)];
        QTemporaryDir dir;
        std::unique_ptr<TinyTmpfs> fs;
        if (isRoot()) {
            fs = std::make_unique<TinyTmpfs>(dir.path(), "size=1m,mode=0755");
            if (!fs->mounted())
                QSKIP(qPrintable(QStringLiteral("root ignores permissions and no read-only tmpfs can be mounted (%1)")
                                     .arg(fs->error())));
        }
        const QMap<QString, QByteArray> old = plantOldFiles(dir.path(), c.fileName);
        QVERIFY(!old.isEmpty());
        if (fs)
            QVERIFY(fs->remountReadOnly());
        else
            QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner));
        expectFailureKeepsOld(c, dir.path(), old,
            QRegularExpression(
                QStringLiteral("read-only|permission|denied|not writable"), QRegularExpression::CaseInsensitiveOption));
        if (!fs)
            QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    }

    void missingFolder_data() { addRows(); }
    void missingFolder()
    {
        QFETCH(int, index);
        const SaveCase c = saveCases()[std::size_t(index)];
        QTemporaryDir dir;
        const QString missing = dir.filePath(QStringLiteral("no/such/folder"));
        QString error;
        const QString path = QDir(missing).filePath(c.fileName);
        QVERIFY(!c.save(path, &error));
        QVERIFY2(error.contains(missing), qPrintable(error));
        QVERIFY2(error.contains(QRegularExpression(
                     QStringLiteral("no such|does not exist|not found"), QRegularExpression::CaseInsensitiveOption)),
            qPrintable(error));
        QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("no"))));
    }
};

QTEST_GUILESS_MAIN(TestSaveFault)
#include "tst_savefault.moc"
