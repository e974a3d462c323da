// SPDX-License-Identifier: MIT
#include "core/tf/tfpresets.h"
#include "ui/tf/tfcurveeditor.h"
#include "ui/tf/tfpointmodel.h"
#include "ui/tf/transferfunctiondock.h"

#include <QAbstractItemModelTester>
#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QSignalSpy>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QUndoStack>

#include <memory>

using namespace palpate;

namespace {

TransferFunction testTf()
{
    TransferFunction tf;
    tf.setPoints({
        { 0.0, glm::vec3(0.0f), 0.0 },
        { 100.0, glm::vec3(0.8f, 0.2f, 0.1f), 0.1 },
        { 200.0, glm::vec3(0.9f, 0.8f, 0.5f), 0.5 },
        { 300.0, glm::vec3(1.0f), 0.9 },
    });
    tf.setStiffnessCurve({ { 0.0, 0.0 }, { 150.0, 0.3 }, { 300.0, 1.0 } });
    return tf;
}

Histogram testHistogram()
{
    Histogram h;
    h.lo = 0.0;
    h.hi = 300.0;
    for (int i = 0; i < 64; ++i)
        h.counts.push_back(std::uint64_t(1 + (i * 37) % 500));
    return h;
}

QPoint toPoint(const QPointF &p)
{
    return p.toPoint();
}

} // namespace

class TstTfEditor : public QObject
{
    Q_OBJECT

private:
    std::unique_ptr<QUndoStack> m_stack;
    std::unique_ptr<TransferFunctionDock> m_dock;
    std::unique_ptr<QAbstractItemModelTester> m_tester;
    TfCurveEditor *m_editor = nullptr;
    TfPointModel *m_model = nullptr;

private Q_SLOTS:
    void init()
    {
        m_stack = std::make_unique<QUndoStack>();
        m_dock = std::make_unique<TransferFunctionDock>(m_stack.get());
        m_dock->setVolumeHistogram(testHistogram(), 0.0, 300.0);
        m_dock->setTransferFunction(testTf());
        m_dock->resize(560, 520);
        m_dock->show();
        QVERIFY(QTest::qWaitForWindowExposed(m_dock.get()));
        m_editor = m_dock->findChild<TfCurveEditor *>(QStringLiteral("tfCurveEditor"));
        QVERIFY(m_editor);
        QVERIFY(m_editor->width() > 200 && m_editor->height() > 100);
        m_model = m_dock->model();
        // Every test runs with the tester watching the model it edits.
        m_tester = std::make_unique<QAbstractItemModelTester>(
            m_model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(m_dock->objectName(), QStringLiteral("transferFunctionDock"));
        QCOMPARE(m_stack->count(), 0); // setTransferFunction leaves no undo entry
    }

    void cleanup()
    {
        m_tester.reset();
        m_dock.reset();
        m_stack.reset();
    }

    void modelPassesTesterThroughEdits()
    {
        TransferFunction tf = testTf();
        tf.addPoint({ 50.0, glm::vec3(0.5f), 0.05 });
        m_dock->setTransferFunction(tf); // one insert
        QCOMPARE(m_model->rowCount(), 5);
        tf.removePoint(0);
        tf.removePoint(0);
        m_dock->setTransferFunction(tf); // contiguous remove
        QCOMPARE(m_model->rowCount(), 3);
        m_dock->setTransferFunction(TransferFunction()); // to empty
        QCOMPARE(m_model->rowCount(), 0);
        m_dock->setTransferFunction(testTf());
        QVERIFY(m_model->setData(m_model->index(1, TfPointModel::OpacityColumn), 0.25));
        QVERIFY(m_model->setData(m_model->index(2, TfPointModel::ColorColumn), QColor(Qt::blue)));
        QVERIFY(m_model->setData(m_model->index(0, TfPointModel::ValueColumn), 250.0)); // re-sorts
        QVERIFY(!m_model->setData(m_model->index(0, TfPointModel::ValueColumn), QStringLiteral("abc")));
        QVERIFY(m_model->removeRows(1, 2));
        QCOMPARE(m_stack->count(), 4);
        while (m_stack->canUndo())
            m_stack->undo();
        QVERIFY(m_model->transferFunction() == testTf());
        QCOMPARE(m_model->data(m_model->index(1, TfPointModel::OpacityColumn)).toDouble(), 0.1);
        QCOMPARE(m_model->data(m_model->index(1, TfPointModel::ColorColumn), Qt::EditRole).value<QColor>(),
            TfPointModel::toQColor(glm::vec3(0.8f, 0.2f, 0.1f)));
    }

    void dragOpacityPointIsOneUndoStep()
    {
        QSignalSpy spy(m_dock.get(), &TransferFunctionDock::transferFunctionChanged);
        const TransferFunction before = m_dock->transferFunction();
        // Grab 6 px off the point's centre: the hit radius is generous.
        const QPoint start = toPoint(m_editor->pointPosition(1)) + QPoint(4, 4);
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
        QCOMPARE(m_editor->selectedPoint(), 1);
        const int moves = 20;
        for (int i = 1; i <= moves; ++i)
            QTest::mouseMove(m_editor, start + QPoint(i, -3 * i));
        const QPoint end = start + QPoint(moves, -3 * moves);
        QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, end);

        const TfPoint moved = m_model->transferFunction().points()[1];
        QVERIFY(qAbs(moved.value - m_editor->valueAt(end.x())) < 1e-9);
        QVERIFY(qAbs(moved.opacity - m_editor->opacityAt(end.y())) < 1e-9);
        QVERIFY(moved.opacity > 0.1);
        QCOMPARE(moved.color, before.points()[1].color);
        QCOMPARE(m_stack->count(), 1);

        // Throttled during the drag, and the last signal carries the final TF.
        QVERIFY(spy.count() >= 1);
        QVERIFY2(spy.count() < moves, qPrintable(QString::number(spy.count())));
        QVERIFY(spy.last().at(0).value<TransferFunction>() == m_dock->transferFunction());

        // The table shows what the curve shows.
        QTableView *table = m_dock->findChild<QTableView *>(QStringLiteral("tfPointTable"));
        QVERIFY(table);
        QCOMPARE(table->model()->index(1, TfPointModel::OpacityColumn).data().toDouble(), moved.opacity);
        QCOMPARE(table->currentIndex().row(), 1);

        const TransferFunction after = m_dock->transferFunction();
        spy.clear();
        m_stack->undo();
        QVERIFY(m_dock->transferFunction() == before);
        QCOMPARE(spy.count(), 1);
        QVERIFY(spy.last().at(0).value<TransferFunction>() == before);
        m_stack->redo();
        QVERIFY(m_dock->transferFunction() == after);
    }

    void dragEmitsLiveWhileMoving()
    {
        QSignalSpy spy(m_dock.get(), &TransferFunctionDock::transferFunctionChanged);
        const QPoint start = toPoint(m_editor->pointPosition(2));
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(m_editor, start + QPoint(5, -5));
        QTest::qWait(3 * TransferFunctionDock::kThrottleMs);
        QTest::mouseMove(m_editor, start + QPoint(10, -10));
        QTRY_VERIFY(spy.count() >= 2); // the renderer follows during the drag, not only on release
        QVERIFY(spy.last().at(0).value<TransferFunction>() == m_dock->transferFunction());
        const int duringDrag = spy.count();
        QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, start + QPoint(10, -10));
        QCOMPARE(spy.count(), duringDrag + 1); // always a final one on release
        QCOMPARE(m_stack->count(), 1);
    }

    void undoDuringDragWins()
    {
        QVERIFY(m_model->setData(m_model->index(1, TfPointModel::OpacityColumn), 0.2));
        const TransferFunction edited = m_model->transferFunction();
        const QPoint start = toPoint(m_editor->pointPosition(2));
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(m_editor, start + QPoint(5, -20));
        m_stack->undo(); // e.g. Ctrl+Z with the mouse still down
        QVERIFY(m_model->transferFunction() == testTf());
        QTest::mouseMove(m_editor, start + QPoint(8, -30));
        QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, start + QPoint(8, -30));
        QVERIFY(m_model->transferFunction() == testTf());
        QCOMPARE(m_stack->count(), 1);
        m_stack->redo();
        QVERIFY(m_model->transferFunction() == edited);
    }

    void doubleClickOnPointOpensColourDialog()
    {
        QTest::mouseDClick(m_editor, Qt::LeftButton, Qt::NoModifier, toPoint(m_editor->pointPosition(2)));
        QCOMPARE(m_model->rowCount(), 4); // no point added
        QCOMPARE(m_editor->selectedPoint(), 2);
        auto *dialog = m_dock->findChild<QColorDialog *>(QStringLiteral("tfColorDialog"));
        QVERIFY(dialog);
        QVERIFY(dialog->isVisible());
        QCOMPARE(dialog->currentColor().rgb(), TfPointModel::toQColor(testTf().points()[2].color).rgb());
        dialog->setCurrentColor(QColor(0, 0, 255));
        dialog->accept();
        QCOMPARE(m_model->transferFunction().points()[2].color, glm::vec3(0.0f, 0.0f, 1.0f));
        QCOMPARE(m_stack->count(), 1);
    }

    void dragKeepsPointBetweenNeighbours()
    {
        const QPoint start = toPoint(m_editor->pointPosition(1));
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(m_editor, toPoint(m_editor->pointPosition(3)) + QPoint(40, 0));
        QTest::mouseRelease(
            m_editor, Qt::LeftButton, Qt::NoModifier, toPoint(m_editor->pointPosition(3)) + QPoint(40, 0));
        const auto &pts = m_model->transferFunction().points();
        QCOMPARE(pts[1].value, 200.0); // stopped at its right neighbour
        QCOMPARE(m_editor->selectedPoint(), 1);
    }

    void tableEditMovesCurve()
    {
        QTableView *table = m_dock->findChild<QTableView *>(QStringLiteral("tfPointTable"));
        QVERIFY(table);
        table->setFocus();
        table->setCurrentIndex(m_model->index(2, TfPointModel::ValueColumn));
        QCOMPARE(m_editor->selectedPoint(), 2); // selection follows the table
        table->edit(m_model->index(2, TfPointModel::ValueColumn));
        auto *spin = table->findChild<QDoubleSpinBox *>(QStringLiteral("tfNumberEditor"));
        QVERIFY(spin);
        spin->setValue(222.5);
        QTest::keyClick(spin, Qt::Key_Return); // the view commits in a queued call
        QTRY_COMPARE(m_model->transferFunction().points()[2].value, 222.5);
        QVERIFY(qAbs(m_editor->valueAt(m_editor->pointPosition(2).x()) - 222.5) < 1e-9);
        QCOMPARE(m_stack->count(), 1);

        table->edit(m_model->index(1, TfPointModel::ColorColumn));
        auto *dialog = table->findChild<QColorDialog *>(QStringLiteral("tfColorDialog"));
        QVERIFY(dialog);
        dialog->setCurrentColor(QColor(0, 255, 0));
        dialog->accept();
        QCOMPARE(m_model->transferFunction().points()[1].color, glm::vec3(0.0f, 1.0f, 0.0f));
        QCOMPARE(m_stack->count(), 2);

        // Cancel leaves the colour as it was. (First let the closed dialog go, so findChild finds the new one.)
        QCoreApplication::sendPostedEvents(nullptr, QEvent::DeferredDelete);
        QVERIFY(!table->findChild<QColorDialog *>(QStringLiteral("tfColorDialog")));
        table->edit(m_model->index(3, TfPointModel::ColorColumn));
        dialog = table->findChild<QColorDialog *>(QStringLiteral("tfColorDialog"));
        QVERIFY(dialog);
        dialog->setCurrentColor(QColor(255, 0, 0));
        dialog->reject();
        QCoreApplication::processEvents();
        QCOMPARE(m_model->transferFunction().points()[3].color, glm::vec3(1.0f));
        QCOMPARE(m_stack->count(), 2);

        m_stack->undo();
        m_stack->undo();
        QVERIFY(m_model->transferFunction() == testTf());
    }

    void closingWithOpenEditorIsSafe()
    {
        // Destroying the dock while a cell editor is open used to commit it into a half-destroyed dock.
        QTableView *table = m_dock->findChild<QTableView *>(QStringLiteral("tfPointTable"));
        QVERIFY(table);
        table->edit(m_model->index(2, TfPointModel::ValueColumn));
        auto *spin = table->findChild<QDoubleSpinBox *>(QStringLiteral("tfNumberEditor"));
        QVERIFY(spin);
        spin->setValue(222.5);
        m_tester.reset();
        m_dock.reset();
        QCOMPARE(m_stack->count(), 0);
    }

    void doubleClickAddsAndDeleteRemoves()
    {
        const QRectF plot = m_editor->plotRect();
        const QPoint empty = QPointF(plot.left() + plot.width() * 0.5 + 13, plot.top() + 10).toPoint();
        QTest::mouseDClick(m_editor, Qt::LeftButton, Qt::NoModifier, empty);
        QCOMPARE(m_model->rowCount(), 5);
        const int added = m_editor->selectedPoint();
        QVERIFY(added > 0);
        QVERIFY(
            qAbs(m_model->transferFunction().points()[std::size_t(added)].value - m_editor->valueAt(empty.x())) < 1e-9);
        m_editor->setFocus();
        QTest::keyClick(m_editor, Qt::Key_Delete);
        QCOMPARE(m_model->rowCount(), 4);
        QCOMPARE(m_stack->count(), 2);
        m_stack->undo();
        QCOMPARE(m_model->rowCount(), 5);
        m_stack->undo();
        QVERIFY(m_model->transferFunction() == testTf());
    }

    void shiftDragIsWindowLevel()
    {
        const QRectF plot = m_editor->plotRect();
        const QPoint start = plot.center().toPoint();
        const double pxToValue = (m_editor->viewHi() - m_editor->viewLo()) / plot.width();
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::ShiftModifier, start);
        QTest::mouseMove(m_editor, start + QPoint(30, 0));
        QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::ShiftModifier, start + QPoint(30, 0));
        const auto &shifted = m_model->transferFunction().points();
        for (std::size_t i = 0; i < shifted.size(); ++i)
            QVERIFY(qAbs(shifted[i].value - (testTf().points()[i].value + 30 * pxToValue)) < 1e-6);

        // Dragging up widens about the centre.
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::ShiftModifier, start);
        QTest::mouseMove(m_editor, start + QPoint(0, -40));
        QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::ShiftModifier, start + QPoint(0, -40));
        const auto &wide = m_model->transferFunction().points();
        QVERIFY(wide.back().value - wide.front().value > 300.0 * 1.1);
        QCOMPARE(wide[1].opacity, 0.1); // shape kept
        QCOMPARE(m_model->transferFunction().stiffnessCurve(), testTf().stiffnessCurve()); // physics untouched
        QCOMPARE(m_stack->count(), 2);
        m_stack->undo();
        m_stack->undo();
        QVERIFY(m_model->transferFunction() == testTf());
    }

    void stiffnessCurveIsEditable()
    {
        auto *check = m_dock->findChild<QCheckBox *>(QStringLiteral("tfStiffnessCheck"));
        QVERIFY(check);
        check->setChecked(true);
        QVERIFY(m_editor->stiffnessEditing());
        const QPoint start = toPoint(m_editor->stiffnessPointPosition(1));
        QTest::mousePress(m_editor, Qt::LeftButton, Qt::NoModifier, start);
        QTest::mouseMove(m_editor, start + QPoint(0, -30));
        QTest::mouseRelease(m_editor, Qt::LeftButton, Qt::NoModifier, start + QPoint(0, -30));
        const auto &curve = m_model->transferFunction().stiffnessCurve();
        QVERIFY(curve[1].stiffness > 0.3);
        QCOMPARE(m_model->transferFunction().points(), testTf().points());
        QCOMPARE(m_stack->count(), 1);
        m_stack->undo();
        QVERIFY(m_model->transferFunction() == testTf());
    }

    void switchingPresetsChangesTf()
    {
        auto *combo = m_dock->findChild<QComboBox *>(QStringLiteral("tfPresetCombo"));
        QVERIFY(combo);
        QVERIFY(combo->count() >= 7);
        // The test curve is no preset's: the combo shows its placeholder.
        QCOMPARE(combo->currentIndex(), -1);
        QCOMPARE(combo->placeholderText(), QStringLiteral("Custom"));
        QSignalSpy spy(m_dock.get(), &TransferFunctionDock::transferFunctionChanged);
        combo->setFocus();
        QTest::keyClick(combo, Qt::Key_Down); // the first preset (Automatic)
        QTest::keyClick(combo, Qt::Key_Down); // the second
        const QString id = combo->currentData().toString();
        QVERIFY(id != QLatin1String(TfPresets::kAutomaticId));
        const auto expected = TfPresets::load(id, testHistogram());
        QVERIFY(expected.has_value());
        QVERIFY(m_dock->transferFunction() == *expected);
        QCOMPARE(spy.count(), 2);
        QVERIFY(spy.last().at(0).value<TransferFunction>() == *expected);

        QVERIFY(m_dock->applyPreset(QLatin1String(TfPresets::kAutomaticId)));
        QVERIFY(m_dock->transferFunction() == TransferFunction::defaultRamp(testHistogram()));
        QCOMPARE(m_stack->count(), 3);
        QCOMPARE(combo->currentData().toString(), QLatin1String(TfPresets::kAutomaticId));
        m_stack->undo();
        QCOMPARE(combo->currentData().toString(), id); // the combo follows the curve through undo
        m_stack->undo();
        m_stack->undo();
        QVERIFY(m_dock->transferFunction() == testTf());
        QCOMPARE(combo->currentIndex(), -1);
    }

    void loadAndSaveFiles()
    {
        QTemporaryDir dir;
        QVERIFY(dir.isValid());
        const QString good = dir.filePath(QStringLiteral("good.json"));
        QVERIFY(m_dock->saveToFile(good));
        QVERIFY(m_dock->applyPreset(QStringLiteral("ct-bone")));
        QVERIFY(m_dock->loadFromFile(good));
        QVERIFY(m_dock->transferFunction() == testTf());

        const QString bad = dir.filePath(QStringLiteral("bad.json"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("{ \"format\": \"palpate-transfer-function\", \"version\": 1, \"points\": [ {");
        f.close();
        const int steps = m_stack->count();
        QString error;
        QVERIFY(!m_dock->loadFromFile(bad, &error));
        QVERIFY2(error.contains(bad), qPrintable(error));
        QVERIFY(m_dock->transferFunction() == testTf());
        QCOMPARE(m_stack->count(), steps);
        auto *status = m_dock->findChild<QLabel *>(QStringLiteral("tfStatusLabel"));
        QVERIFY(status && status->isVisible() && status->text().contains(QStringLiteral("bad.json")));
    }
};

QTEST_MAIN(TstTfEditor)
#include "tst_tfeditor.moc"
