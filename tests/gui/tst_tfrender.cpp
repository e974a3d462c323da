// SPDX-License-Identifier: MIT
// The transfer-function editor drives what the 3D view shows: in the real main window, dragging an opacity point
// with the mouse changes the model and the rendered frame, undo brings the frame back, and switching presets
// re-renders.
#include "core/tf/tfpresets.h"
#include "ui/tf/tfcurveeditor.h"
#include "ui/tf/transferfunctiondock.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guitestmain.h"

#include <QComboBox>

using namespace palpate;

namespace {

QImage frameOf(MainWindow &w)
{
    QApplication::processEvents();
    return w.volumeView()->grabFramebuffer();
}

} // namespace

class TestTfRender : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void dragChangesFrameAndUndoRestoresIt()
    {
        MainWindow window;
        window.resize(900, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openVolumeQuietly(QStringLiteral("phantom:shell:32")).ok());
        auto *dock = window.findChild<TransferFunctionDock *>(QStringLiteral("transferFunctionDock"));
        QVERIFY(dock);
        dock->raise();
        TfCurveEditor *editor = dock->editor();
        QVERIFY(QTest::qWaitForWindowExposed(editor->window()));
        const TransferFunction before = window.workspace()->transferFunction();
        const QImage frameBefore = frameOf(window);

        // The most opaque point, dragged most of the way down the opacity axis.
        int index = 0;
        for (int i = 0; i < int(before.points().size()); ++i)
            if (before.points()[std::size_t(i)].opacity > before.points()[std::size_t(index)].opacity)
                index = i;
        const QPoint start = editor->pointPosition(index).toPoint();
        const QPoint end(start.x(), int(editor->plotRect().bottom()) - 4);
        QTest::mousePress(editor, Qt::LeftButton, Qt::NoModifier, start);
        for (int i = 1; i <= 8; ++i)
            QTest::mouseMove(editor, start + (end - start) * i / 8);
        QTest::mouseRelease(editor, Qt::LeftButton, Qt::NoModifier, end);
        QTRY_VERIFY(!(window.workspace()->transferFunction() == before));
        QVERIFY(window.workspace()->transferFunction().points()[std::size_t(index)].opacity
            < before.points()[std::size_t(index)].opacity);
        const QImage frameAfter = frameOf(window);
        QVERIFY2(frameAfter != frameBefore, "the rendered frame did not follow the TF edit");

        window.workspace()->undoStack()->undo();
        QTRY_VERIFY(window.workspace()->transferFunction() == before);
        QCOMPARE(frameOf(window), frameBefore);
    }

    void presetSwitchRerenders()
    {
        MainWindow window;
        window.resize(900, 700);
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        QVERIFY(window.openVolumeQuietly(QStringLiteral("phantom:shepp-logan:48")).ok());
        auto *combo = window.findChild<QComboBox *>(QStringLiteral("tfPresetCombo"));
        QVERIFY(combo);
        const QImage before = frameOf(window);
        const int bone = combo->findData(QStringLiteral("ct-bone"));
        QVERIFY(bone >= 0);
        combo->setCurrentIndex(bone);
        Q_EMIT combo->activated(bone);
        const auto expected = TfPresets::load(QStringLiteral("ct-bone"), window.workspace()->volume()->histogram());
        QVERIFY(expected);
        QTRY_VERIFY(window.workspace()->transferFunction() == *expected);
        const QImage after = frameOf(window);
        QVERIFY2(after != before, "switching to the CT bone preset did not change the frame");
    }
};

PALPATE_GUI_TEST_MAIN(TestTfRender)
#include "tst_tfrender.moc"
