// SPDX-License-Identifier: MIT
// The first window: opens a file through the same path as File ▸ Open, renders a non-empty frame, and keeps
// the current volume when an open fails.
#include "core/io/rawwriter.h"
#include "core/phantom/sphericalshell.h"
#include "core/tf/tfpresets.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guitestmain.h"

#include <QComboBox>
#include <QLabel>
#include <QMessageBox>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTimer>

using namespace palpate;

namespace {

bool hasContent(const QImage &img)
{
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (qGray(img.pixel(x, y)) > 24)
                return true;
    return false;
}

// Answers the next message box (exec() blocks the test otherwise) and remembers its text.
void acceptNextMessageBox(QString *text)
{
    QTimer::singleShot(0, [text] {
        for (QWidget *w : QApplication::topLevelWidgets()) {
            if (auto *box = qobject_cast<QMessageBox *>(w); box && box->isVisible()) {
                *text = box->informativeText();
                box->accept();
                return;
            }
        }
        acceptNextMessageBox(text);
    });
}

} // namespace

class TestMainWindow : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void opensFileAndRendersFrame()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        VolumePtr shell = sphericalShell(40);
        QVERIFY(shell);
        const QString path = dir.filePath(QStringLiteral("shell_40x40x40_uint8.raw"));
        QVERIFY(writeRawVolume(*shell, path, RawHeaderKind::Nhdr).ok());

        MainWindow window;
        window.resize(640, 480);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openVolume(path));
        QCOMPARE(window.workspace()->volume()->dims(), glm::ivec3(40));
        QVERIFY(window.findChild<QLabel *>(QStringLiteral("volumeLabel"))->text().contains(QStringLiteral("40×40×40")));
        QVERIFY(window.windowTitle().contains(QStringLiteral("shell_40x40x40_uint8.raw")));

        window.volumeView()->renderSettings().lodResolutionScale = 1.0;
        const QImage frame = window.volumeView()->grabFramebuffer();
        QVERIFY(!frame.isNull());
        QVERIFY2(hasContent(frame), "the rendered frame is black");
    }

    void presetComboNamesTheOpeningPreset()
    {
        // The Shepp-Logan phantom opens with its own preset (initialTransferFunction), and the TF dock says which.
        MainWindow window;
        QVERIFY(window.openVolumeQuietly(QStringLiteral("phantom:shepp-logan:32")).ok());
        auto *combo = window.findChild<QComboBox *>(QStringLiteral("tfPresetCombo"));
        QVERIFY(combo);
        QCOMPARE(combo->currentData().toString(), QStringLiteral("phantom-shepp-logan"));
        // A volume without one opens with the automatic ramp.
        QVERIFY(window.openVolumeQuietly(QStringLiteral("phantom:shell:24")).ok());
        QCOMPARE(combo->currentData().toString(), QLatin1String(TfPresets::kAutomaticId));
    }

    void ctOutsideItsPresetOpensWithTheRampAndSaysSo()
    {
        // Air and lung only (no window in the file): the soft-tissue preset would show a black picture.
        VolumeGeometry g;
        g.dims = glm::ivec3(16);
        VolumePtr ct = Volume::create(g, VoxelType::Int16);
        for (int k = 0; k < 16; ++k)
            for (int j = 0; j < 16; ++j)
                for (int i = 0; i < 16; ++i)
                    ct->setValue(i, j, k, -1000.0 + 25.0 * ((i + j + k) % 16));
        ct->markModified();
        ct->metadata.insert(QStringLiteral("Modality"), QStringLiteral("CT"));
        MainWindow window;
        window.workspace()->setVolume(ct, QStringLiteral("lung.nrrd"), {});
        QCOMPARE(window.workspace()->transferFunction(), TransferFunction::defaultRamp(ct->histogram()));
        const QString message = window.statusBar()->currentMessage();
        QVERIFY2(message.contains(QLatin1String("soft-tissue")) && message.contains(QLatin1String("ramp")),
            qPrintable(message));
        // A volume its preset shows says nothing.
        QVERIFY(window.openVolumeQuietly(QStringLiteral("phantom:shepp-logan:32")).ok());
        QVERIFY2(window.statusBar()->currentMessage().isEmpty(), qPrintable(window.statusBar()->currentMessage()));
    }

    void failedOpenKeepsCurrentVolume()
    {
        QTemporaryDir dir;
        // A NRRD header promising 8 voxels followed by 2 bytes: definitely broken, nothing to ask the user.
        const QString bad = dir.filePath(QStringLiteral("truncated.nrrd"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("NRRD0004\ntype: uchar\ndimension: 3\nsizes: 2 2 2\nencoding: raw\n\n12");
        f.close();

        MainWindow window;
        window.show();
        QVERIFY(window.openVolumeQuietly(QStringLiteral("phantom:shell:24")).ok());
        const ConstVolumePtr before = window.workspace()->volume();

        QString shown;
        acceptNextMessageBox(&shown);
        QVERIFY(!window.openVolume(bad));
        QCOMPARE(window.workspace()->volume(), before);
        QVERIFY2(shown.contains(bad), qPrintable(shown));
        QVERIFY(!window.lastError().isEmpty());
    }
};

PALPATE_GUI_TEST_MAIN(TestMainWindow)
#include "tst_mainwindow.moc"
