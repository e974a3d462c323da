// SPDX-License-Identifier: MIT
// The deformation's file actions through the menus (paths from an injected provider instead of file dialogs):
// save, reset, load round-trips the field bit for bit; the unsaved-changes prompt appears when there is
// unsaved work (close, open another volume, load) and not after a save; failures are shown and keep the field.
#include "ui/deform/deformationactions.h"
#include "ui/tools/toolcontroller.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/unsavedchangesguard.h"
#include "ui/window/workspace.h"

#include "common/guitestmain.h"

#include <QAbstractButton>
#include <QAction>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFile>
#include <QLabel>
#include <QMessageBox>
#include <QPushButton>
#include <QSpinBox>
#include <QTemporaryDir>
#include <QTimer>
#include <QUndoStack>

#include <cstring>

using namespace palpate;

namespace {

bool sameBits(const std::vector<glm::vec3> &a, const std::vector<glm::vec3> &b)
{
    return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

// Answers the next message box named `name` by clicking its button named `button`; *seen counts the boxes.
void answerNextBox(const QString &name, const QString &button, int *seen)
{
    QTimer::singleShot(10, [=] {
        for (QWidget *w : QApplication::topLevelWidgets()) {
            auto *box = qobject_cast<QMessageBox *>(w);
            if (box && box->isVisible() && box->objectName() == name) {
                ++*seen;
                if (auto *b = box->findChild<QAbstractButton *>(button))
                    b->click();
                else
                    box->accept();
                return;
            }
        }
        answerNextBox(name, button, seen);
    });
}

QAction *action(MainWindow &w, const char *name)
{
    return w.findChild<QAction *>(QString::fromLatin1(name));
}

void grabSomething(MainWindow &w)
{
    Workspace *ws = w.workspace();
    GrabTool &g = w.toolController()->grabTool();
    g.setRadiusMm(6.0);
    const glm::dvec3 p = ws->volume()->geometry().indexToPhysical(glm::dvec3(16.0, 16.0, 4.0));
    QVERIFY(g.beginGrab(p, glm::dvec3(0.0, 0.0, 1.0)));
    g.dragTo(p + glm::dvec3(4.0, 2.0, 0.0));
    g.endStroke();
    QVERIFY(!ws->deformation().field().isZero());
}

} // namespace

class TestDeformFiles : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_dir;
    void open(MainWindow &w)
    {
        w.resize(320, 240);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        QVERIFY(w.openVolumeQuietly(QStringLiteral("phantom:shell:32")).ok());
        w.workspace()->setDeformationResolution(glm::ivec3(16));
    }
    void provide(MainWindow &w, const QString &path)
    {
        w.deformationActions()->setPathProvider([path](DeformationActions::PathKind, const QString &) { return path; });
    }

private Q_SLOTS:
    void saveResetLoadRoundTrips()
    {
        MainWindow w;
        open(w);
        grabSomething(w);
        QVERIFY(w.isWindowModified());
        const std::vector<glm::vec3> deformed = w.workspace()->deformation().field().values();
        const QString path = m_dir.filePath(QStringLiteral("state.nrrd"));
        provide(w, path);

        action(w, "actionSaveDeformation")->trigger();
        QVERIFY(QFile::exists(path));
        QVERIFY(!w.isWindowModified());

        action(w, "actionResetDeformation")->trigger();
        QVERIFY(w.workspace()->deformation().field().isZero());
        QVERIFY(w.isWindowModified());
        QCOMPARE(w.workspace()->undoStack()->text(w.workspace()->undoStack()->index() - 1),
            QStringLiteral("Reset deformation"));

        int prompts = 0;
        answerNextBox(QStringLiteral("unsavedChangesBox"), QStringLiteral("unsavedDiscardButton"), &prompts);
        action(w, "actionLoadDeformation")->trigger();
        QCOMPARE(prompts, 1); // the reset was unsaved
        QVERIFY(sameBits(w.workspace()->deformation().field().values(), deformed));
        QVERIFY(!w.isWindowModified());
        // The load is one undo step: undo gives the reset field back, redo the loaded one.
        w.workspace()->undoStack()->undo();
        QVERIFY(w.workspace()->deformation().field().isZero());
        w.workspace()->undoStack()->redo();
        QVERIFY(sameBits(w.workspace()->deformation().field().values(), deformed));
        // Undo of the reset and the stroke beneath still works after the load was undone.
        w.workspace()->undoStack()->setIndex(0);
        QVERIFY(w.workspace()->deformation().field().isZero());
    }

    void gridResolutionIsUndoable()
    {
        MainWindow w;
        open(w);
        grabSomething(w);
        const DeformationState before = w.workspace()->deformation().state();
        action(w, "actionGrid_24")->trigger();
        QVERIFY(w.workspace()->deformation().nodes() != before.field.nodes());
        QVERIFY(action(w, "actionGrid_24")->isChecked());
        w.workspace()->undoStack()->undo();
        QCOMPARE(w.workspace()->deformation().nodes(), before.field.nodes());
        QVERIFY(sameBits(w.workspace()->deformation().field().values(), before.field.values()));
        QVERIFY(w.workspace()->deformation().strokes() == before.strokes);
    }

    void tissueDialogSetsParamsUndoably()
    {
        MainWindow w;
        open(w);
        const ChainMailParams before = w.workspace()->deformation().params();
        QTimer::singleShot(50, [] {
            for (QWidget *top : QApplication::topLevelWidgets())
                if (auto *d = qobject_cast<QDialog *>(top); d && d->objectName() == QStringLiteral("tissueDialog")) {
                    d->findChild<QDoubleSpinBox *>(QStringLiteral("softCompressionSpin"))->setValue(20.0);
                    d->findChild<QSpinBox *>(QStringLiteral("relaxSpin"))->setValue(3);
                    d->accept();
                }
        });
        action(w, "actionTissue")->trigger();
        QCOMPARE(w.workspace()->deformation().params().limits(TissueClass::Soft).compression, 0.2);
        QCOMPARE(w.workspace()->deformation().params().relaxIterations, 3);
        QVERIFY(w.workspace()->deformation().field().isZero()); // the limits shape strokes to come only
        w.workspace()->undoStack()->undo();
        QVERIFY(w.workspace()->deformation().params() == before);
        // Limits that would let the tissue fold cannot be accepted.
        QTimer::singleShot(50, [] {
            for (QWidget *top : QApplication::topLevelWidgets())
                if (auto *d = qobject_cast<QDialog *>(top); d && d->objectName() == QStringLiteral("tissueDialog")) {
                    d->findChild<QDoubleSpinBox *>(QStringLiteral("softShearSpin"))->setValue(60.0);
                    auto *box = d->findChild<QDialogButtonBox *>();
                    QVERIFY(!box->button(QDialogButtonBox::Ok)->isEnabled());
                    QVERIFY(!d->findChild<QLabel *>(QStringLiteral("tissueWarning"))->text().isEmpty());
                    d->reject();
                }
        });
        action(w, "actionTissue")->trigger();
        QVERIFY(w.workspace()->deformation().params() == before);
    }

    void failedLoadKeepsDeformation()
    {
        MainWindow w;
        open(w);
        grabSomething(w);
        const std::vector<glm::vec3> deformed = w.workspace()->deformation().field().values();
        const QString bad = m_dir.filePath(QStringLiteral("bad.nrrd"));
        QFile f(bad);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("NRRD0004\ntype: float\ndimension: 4\nsizes: 3 4 4\n\n");
        f.close();
        provide(w, bad);
        int prompts = 0, errors = 0;
        answerNextBox(QStringLiteral("unsavedChangesBox"), QStringLiteral("unsavedDiscardButton"), &prompts);
        answerNextBox(QStringLiteral("deformationErrorBox"), QString(), &errors);
        QVERIFY(!w.deformationActions()->loadStateInteractively());
        QCOMPARE(errors, 1);
        QVERIFY(w.deformationActions()->lastError().contains(bad));
        QVERIFY(sameBits(w.workspace()->deformation().field().values(), deformed));
        QVERIFY(w.isWindowModified());
    }

    void exportsDisplacementField()
    {
        MainWindow w;
        open(w);
        grabSomething(w);
        for (const char *name : { "field.nrrd", "field.mha", "field.nii.gz" }) {
            const QString path = m_dir.filePath(QString::fromLatin1(name));
            provide(w, path);
            action(w, "actionExportDisplacement")->trigger();
            QVERIFY2(QFile::exists(path), name);
            QVERIFY(QFile(path).size() > 100);
        }
        QVERIFY(!w.deformationActions()->exportField(m_dir.filePath(QStringLiteral("field.txt"))));
        QVERIFY(w.deformationActions()->lastError().contains(QStringLiteral(".nrrd")));
        QVERIFY(w.isWindowModified()); // an export is not a save of the state
    }

    void promptsOnlyWithUnsavedWork()
    {
        MainWindow w;
        open(w);
        UnsavedChangesGuard *guard = w.deformationActions()->guard();
        QVERIFY(w.close()); // nothing done yet: closes without asking
        QCOMPARE(guard->promptCount(), 0);
        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));

        grabSomething(w);
        int prompts = 0;
        answerNextBox(QStringLiteral("unsavedChangesBox"), QStringLiteral("unsavedCancelButton"), &prompts);
        QVERIFY(!w.close()); // cancelled: the window stays
        QCOMPARE(prompts, 1);
        QVERIFY(w.isVisible());

        answerNextBox(QStringLiteral("unsavedChangesBox"), QStringLiteral("unsavedCancelButton"), &prompts);
        QVERIFY(!w.openVolume(QStringLiteral("phantom:shell:24")));
        QCOMPARE(prompts, 2);
        QCOMPARE(w.workspace()->source(), QStringLiteral("phantom:shell:32"));
        QVERIFY(!w.workspace()->deformation().field().isZero());

        // Save from the prompt itself, then close: saved, so it closes.
        const QString path = m_dir.filePath(QStringLiteral("fromprompt.nrrd"));
        provide(w, path);
        answerNextBox(QStringLiteral("unsavedChangesBox"), QStringLiteral("unsavedSaveButton"), &prompts);
        QVERIFY(w.close());
        QCOMPARE(prompts, 3);
        QVERIFY(QFile::exists(path));
        QVERIFY(!w.isWindowModified());

        w.show();
        QVERIFY(QTest::qWaitForWindowExposed(&w));
        const int asked = guard->promptCount();
        QVERIFY(w.close()); // after the save: no prompt
        QCOMPARE(guard->promptCount(), asked);
    }
};

PALPATE_GUI_TEST_MAIN(TestDeformFiles)
#include "tst_deformfiles.moc"
