// SPDX-License-Identifier: MIT
// File ▸ Export View as PNG under real file-system faults (the other saves are in
// tests/integration/tst_savefault.cpp; this one lives in the ui layer): a full disk (a 64 KiB tmpfs filled to the
// last byte, root only), a read-only folder and a missing folder. The save must fail with the path and a reason in
// words, leave the old PNG byte for byte as it was, and leave no temporary file behind.
#include "common/savefaultfixtures.h"

#include "ui/files/screenshotaction.h"

#include <QDir>
#include <QFileInfo>
#include <QImage>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>

#include <memory>

using namespace palpate;
using palpate::test::readFileBytes;

namespace {

// Small and noisy: its PNG (a few kB) fits Qt's write buffer, the case where an unflushed commit went wrong.
QImage testImage()
{
    QImage img(48, 32, QImage::Format_RGB32);
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            img.setPixel(x, y, qRgb((x * 73 + y * 31) & 0xff, (x * y * 7) & 0xff, (x ^ y) * 5 & 0xff));
    return img;
}

QStringList listing(const QString &dir)
{
    return QDir(dir).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot);
}

} // namespace

class TestScreenshotFault : public QObject
{
    Q_OBJECT

    static constexpr const char *kOld = "an older PNG that must survive";

    static void expectFailureKeepsOld(const QString &dir, const QRegularExpression &reason)
    {
        const QString path = QDir(dir).filePath(QStringLiteral("view.png"));
        const QStringList before = listing(dir);
        QString error;
        QVERIFY(!ScreenshotAction::savePng(testImage(), path, &error));
        QVERIFY2(error.contains(path), qPrintable(error));
        QVERIFY2(error.contains(reason),
            qPrintable(QStringLiteral("'%1' does not say why (expected /%2/)").arg(error, reason.pattern())));
        QCOMPARE(readFileBytes(path), QByteArray(kOld));
        QCOMPARE(listing(dir), before);
    }

    static bool plantOld(const QString &dir)
    {
        QFile f(QDir(dir).filePath(QStringLiteral("view.png")));
        return f.open(QIODevice::WriteOnly) && f.write(kOld) == qint64(qstrlen(kOld));
    }

private Q_SLOTS:
    void saveReplacesTheOldFile()
    {
        QTemporaryDir dir;
        QVERIFY(plantOld(dir.path()));
        const QString path = dir.filePath(QStringLiteral("view.png"));
        QString error;
        QVERIFY2(ScreenshotAction::savePng(testImage(), path, &error), qPrintable(error));
        QCOMPARE(QImage(path).convertToFormat(QImage::Format_RGB32), testImage());
        QCOMPARE(listing(dir.path()), QStringList { QStringLiteral("view.png") });
    }

    void fullDisk()
    {
        if (!test::runningAsRoot())
            QSKIP("a full disk needs a tiny tmpfs, and mounting one needs root");
        QTemporaryDir dir;
        test::TinyTmpfs fs(dir.path(), "size=64k,mode=0755");
        if (!fs.mounted())
            QSKIP(qPrintable(QStringLiteral("cannot mount a tmpfs here (%1): no full-disk test").arg(fs.error())));
        QVERIFY(plantOld(dir.path()));
        QVERIFY(test::fillUp(dir.path()));
        expectFailureKeepsOld(dir.path(),
            QRegularExpression(QStringLiteral("space|full|quota"), QRegularExpression::CaseInsensitiveOption));
    }

    void readOnlyFolder()
    {
        QTemporaryDir dir;
        std::unique_ptr<test::TinyTmpfs> fs;
        if (test::runningAsRoot()) {
            fs = std::make_unique<test::TinyTmpfs>(dir.path(), "size=1m,mode=0755");
            if (!fs->mounted())
                QSKIP(qPrintable(QStringLiteral("root ignores permissions and no read-only tmpfs can be mounted (%1)")
                                     .arg(fs->error())));
        }
        QVERIFY(plantOld(dir.path()));
        if (fs)
            QVERIFY(fs->remountReadOnly());
        else
            QVERIFY(QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::ExeOwner));
        expectFailureKeepsOld(dir.path(),
            QRegularExpression(
                QStringLiteral("read-only|permission|denied|not writable"), QRegularExpression::CaseInsensitiveOption));
        if (!fs)
            QFile::setPermissions(dir.path(), QFile::ReadOwner | QFile::WriteOwner | QFile::ExeOwner);
    }

    void missingFolder()
    {
        QTemporaryDir dir;
        const QString missing = dir.filePath(QStringLiteral("no/such/folder"));
        QString error;
        QVERIFY(!ScreenshotAction::savePng(testImage(), QDir(missing).filePath(QStringLiteral("view.png")), &error));
        QVERIFY2(error.contains(missing), qPrintable(error));
        QVERIFY2(error.contains(QRegularExpression(
                     QStringLiteral("no such|does not exist|not found"), QRegularExpression::CaseInsensitiveOption)),
            qPrintable(error));
        QVERIFY(!QFileInfo::exists(dir.filePath(QStringLiteral("no"))));
    }
};

QTEST_GUILESS_MAIN(TestScreenshotFault)
#include "tst_screenshotfault.moc"
