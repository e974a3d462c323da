// SPDX-License-Identifier: MIT
// View ▸ Layout driven through its keyboard shortcuts on a shown main window: the four arrangements show the views
// they name with the geometry they promise (Ctrl+Alt+1…4), M maximises the view under the mouse cursor and M
// again puts back the arrangement it came from, and a session keeps the arrangement (an older session without
// it opens as 2×2).
#include "ui/files/sessionactions.h"
#include "ui/views/sliceview.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include "common/guiinspect.h"
#include "common/guitestmain.h"

#include <QAction>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>

using namespace palpate;

namespace {

constexpr Qt::KeyboardModifiers kLayoutModifiers = Qt::ControlModifier | Qt::AltModifier;

ViewLayout *layoutOf(MainWindow &w)
{
    return w.findChild<ViewLayout *>(QStringLiteral("viewLayout"));
}

QWidget *viewOf(MainWindow &w, int index)
{
    return layoutOf(w)->view(index);
}

QList<int> shownViews(MainWindow &w)
{
    QList<int> shown;
    for (int i = 0; i < ViewLayout::ViewCount; ++i)
        if (viewOf(w, i)->isVisible())
            shown << i;
    return shown;
}

// A view's rectangle in the layout's coordinates.
QRect placeOf(MainWindow &w, int index)
{
    QWidget *v = viewOf(w, index);
    return QRect(v->mapTo(layoutOf(w), QPoint(0, 0)), v->size());
}

QAction *action(MainWindow &w, const char *name)
{
    return w.findChild<QAction *>(QLatin1String(name));
}

} // namespace

class TestViewLayout : public QObject
{
    Q_OBJECT
private:
    QTemporaryDir m_settings;

    // A shown, active 1280×860 window on a small volume, so shortcuts reach its actions.
    bool showWindow(MainWindow &w)
    {
        if (!w.openVolumeQuietly(QStringLiteral("phantom:shell:24")).ok())
            return false;
        w.resize(1280, 860);
        w.show();
        w.activateWindow();
        return QTest::qWaitForWindowExposed(&w) && QTest::qWaitForWindowActive(&w);
    }

    // Presses a layout shortcut and waits for Qt to lay the views out anew.
    static void press(MainWindow &w, Qt::Key key, Qt::KeyboardModifiers modifiers = kLayoutModifiers)
    {
        QTest::keyClick(&w, key, modifiers);
        QApplication::processEvents();
    }

private Q_SLOTS:
    void initTestCase() { test::isolateSettings(m_settings.path()); }

    void opensInTheGrid()
    {
        MainWindow w;
        QVERIFY(showWindow(w));
        QCOMPARE(layoutOf(w)->arrangement(), ViewLayout::Arrangement::Grid);
        QVERIFY(action(w, "actionLayoutGrid")->isChecked());
        QCOMPARE(shownViews(w), QList<int>({ 0, 1, 2, 3 }));
        const QRect area = layoutOf(w)->rect();
        for (int i = 0; i < ViewLayout::ViewCount; ++i) {
            const QRect r = placeOf(w, i);
            QVERIFY2(std::abs(r.width() - area.width() / 2) <= 2 && std::abs(r.height() - area.height() / 2) <= 2,
                qPrintable(QStringLiteral("view %1 is %2×%3 in %4×%5")
                               .arg(i)
                               .arg(r.width())
                               .arg(r.height())
                               .arg(area.width())
                               .arg(area.height())));
        }
    }

    void noShortcutIsTakenTwice()
    {
        // The layout's keys were picked against every other action of the window: a clash would make Qt trigger
        // neither ("ambiguous shortcut").
        MainWindow w;
        QHash<QKeySequence, QString> owner;
        for (QAction *a : w.findChildren<QAction *>()) {
            if (a->shortcutContext() == Qt::WidgetShortcut)
                continue; // only where its widget has the focus
            for (const QKeySequence &k : a->shortcuts()) {
                QVERIFY2(!owner.contains(k),
                    qPrintable(QStringLiteral("%1 is %2 and %3")
                                   .arg(k.toString(), owner.value(k), a->objectName() + QLatin1Char('/') + a->text())));
                owner.insert(k, a->objectName() + QLatin1Char('/') + a->text());
            }
        }
        for (const char *name : { "actionLayout3D", "actionLayoutGrid", "actionLayoutColumn", "actionLayoutSlices",
                 "actionMaximiseUnderCursor" })
            QVERIFY2(!action(w, name)->shortcut().isEmpty(), name);
    }

    void shortcutsArrangeTheViews()
    {
        MainWindow w;
        QVERIFY(showWindow(w));
        ViewLayout *layout = layoutOf(w);
        const QRect area = layout->rect();

        // Ctrl+Alt+1: the 3D view alone fills the area.
        press(w, Qt::Key_1);
        QCOMPARE(layout->arrangement(), ViewLayout::Arrangement::Only3D);
        QVERIFY(action(w, "actionLayout3D")->isChecked());
        QVERIFY(!action(w, "actionLayoutGrid")->isChecked());
        QCOMPARE(shownViews(w), QList<int>({ ViewLayout::View3D }));
        QCOMPARE(placeOf(w, ViewLayout::View3D), area);

        // Ctrl+Alt+3: the 3D view large, the three slices stacked in one column beside it.
        press(w, Qt::Key_3);
        QCOMPARE(layout->arrangement(), ViewLayout::Arrangement::Column);
        QVERIFY(action(w, "actionLayoutColumn")->isChecked());
        QCOMPARE(shownViews(w), QList<int>({ 0, 1, 2, 3 }));
        const QRect big = placeOf(w, ViewLayout::View3D);
        QCOMPARE(big.height(), area.height());
        QVERIFY2(big.width() >= area.width() * 7 / 10, qPrintable(QString::number(big.width())));
        for (int i = ViewLayout::ViewAxial; i <= ViewLayout::ViewSagittal; ++i) {
            const QRect s = placeOf(w, i);
            QVERIFY2(big.width() > 2 * s.width() && big.height() > 2 * s.height(),
                qPrintable(QStringLiteral("slice %1: %2×%3 beside %4×%5")
                               .arg(i)
                               .arg(s.width())
                               .arg(s.height())
                               .arg(big.width())
                               .arg(big.height())));
            QVERIFY(s.left() > big.right()); // beside it, not under it
            QCOMPARE(s.left(), placeOf(w, ViewLayout::ViewAxial).left()); // one column
            if (i > ViewLayout::ViewAxial)
                QVERIFY(s.top() > placeOf(w, i - 1).bottom());
        }

        // Ctrl+Alt+4: the three slices side by side, no 3D view.
        press(w, Qt::Key_4);
        QCOMPARE(layout->arrangement(), ViewLayout::Arrangement::SlicesOnly);
        QVERIFY(action(w, "actionLayoutSlices")->isChecked());
        QCOMPARE(shownViews(w), QList<int>({ 1, 2, 3 }));
        for (int i = ViewLayout::ViewAxial; i <= ViewLayout::ViewSagittal; ++i) {
            const QRect s = placeOf(w, i);
            QCOMPARE(s.height(), area.height());
            QVERIFY(std::abs(s.width() - area.width() / 3) <= 3);
        }

        // Ctrl+Alt+2: back to 2×2.
        press(w, Qt::Key_2);
        QCOMPARE(layout->arrangement(), ViewLayout::Arrangement::Grid);
        QCOMPARE(shownViews(w), QList<int>({ 0, 1, 2, 3 }));
        QCOMPARE(placeOf(w, ViewLayout::View3D).topLeft(), QPoint(0, 0));
        QVERIFY(std::abs(placeOf(w, ViewLayout::View3D).width() - area.width() / 2) <= 2);
        QVERIFY(placeOf(w, ViewLayout::ViewSagittal).top() > placeOf(w, ViewLayout::ViewAxial).bottom());
    }

    void mMaximisesTheViewUnderTheCursor()
    {
        MainWindow w;
        QVERIFY(showWindow(w));
        ViewLayout *layout = layoutOf(w);
        press(w, Qt::Key_3); // from the column arrangement, to see that M comes back to it
        const QRect area = layout->rect();
        QWidget *coronal = layout->sliceView(SliceOrientation::Coronal);

        QTest::mouseMove(coronal, coronal->rect().center());
        QTRY_VERIFY(coronal->underMouse());
        press(w, Qt::Key_M, Qt::NoModifier);
        QCOMPARE(layout->maximised(), int(ViewLayout::ViewCoronal));
        QCOMPARE(shownViews(w), QList<int>({ ViewLayout::ViewCoronal }));
        QCOMPARE(placeOf(w, ViewLayout::ViewCoronal), area);

        // The second press restores the arrangement, wherever the cursor is now.
        press(w, Qt::Key_M, Qt::NoModifier);
        QCOMPARE(layout->maximised(), -1);
        QCOMPARE(layout->arrangement(), ViewLayout::Arrangement::Column);
        QCOMPARE(shownViews(w), QList<int>({ 0, 1, 2, 3 }));
        QVERIFY(placeOf(w, ViewLayout::ViewCoronal).width() < area.width() / 2);

        // Over the 3D view, the 3D view.
        QWidget *view3d = w.volumeView();
        QTest::mouseMove(view3d, view3d->rect().center());
        QTRY_VERIFY(view3d->underMouse());
        press(w, Qt::Key_M, Qt::NoModifier);
        QCOMPARE(layout->maximised(), int(ViewLayout::View3D));
        QCOMPARE(placeOf(w, ViewLayout::View3D), area);
        // Choosing an arrangement ends the maximised view too.
        press(w, Qt::Key_2);
        QCOMPARE(layout->maximised(), -1);
        QCOMPARE(shownViews(w), QList<int>({ 0, 1, 2, 3 }));
    }

    void hidingTheFocusedViewKeepsTheShortcuts()
    {
        // The 3D view has the keyboard focus and the slices arrangement hides it: M must still reach the layout,
        // not a line edit the focus fell to.
        MainWindow w;
        QVERIFY(showWindow(w));
        ViewLayout *layout = layoutOf(w);
        w.volumeView()->setFocus();
        QTRY_VERIFY(w.volumeView()->hasFocus());
        press(w, Qt::Key_4);
        QCOMPARE(shownViews(w), QList<int>({ 1, 2, 3 }));
        QWidget *focus = QApplication::focusWidget();
        QVERIFY2(focus && layout->isAncestorOf(focus) && focus->isVisible(),
            qPrintable(focus ? focus->objectName() : QStringLiteral("nothing")));
        QWidget *axial = layout->sliceView(SliceOrientation::Axial);
        QTest::mouseMove(axial, axial->rect().center());
        QTRY_VERIFY(axial->underMouse());
        press(w, Qt::Key_M, Qt::NoModifier);
        QCOMPARE(layout->maximised(), int(ViewLayout::ViewAxial));
        press(w, Qt::Key_M, Qt::NoModifier);
        QCOMPARE(layout->maximised(), -1);
        QCOMPARE(shownViews(w), QList<int>({ 1, 2, 3 }));
    }

    void sessionKeepsTheArrangement()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("column.palpate"));
        QString error;
        {
            MainWindow a;
            QVERIFY(showWindow(a));
            press(a, Qt::Key_3);
            QVERIFY2(a.sessionActions()->saveSession(path, &error), qPrintable(error));
        }
        QFile f(path);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QJsonObject root = QJsonDocument::fromJson(f.readAll()).object();
        f.close();
        QCOMPARE(root.value(QLatin1String("window")).toObject().value(QLatin1String("layout")).toString(),
            QStringLiteral("3d-column"));

        MainWindow b;
        QVERIFY(showWindow(b));
        QVERIFY2(b.sessionActions()->openSession(path, &error), qPrintable(error));
        QCOMPARE(layoutOf(b)->arrangement(), ViewLayout::Arrangement::Column);
        QVERIFY(action(b, "actionLayoutColumn")->isChecked());
        QTRY_VERIFY(placeOf(b, ViewLayout::View3D).width() > 2 * placeOf(b, ViewLayout::ViewAxial).width());

        // The same session as an older Palpate wrote it, without "layout" (its deformation is the same file):
        // 2×2, even over another arrangement.
        QJsonObject window = root.value(QLatin1String("window")).toObject();
        window.remove(QLatin1String("layout"));
        root[QLatin1String("window")] = window;
        const QString old = dir.filePath(QStringLiteral("old.palpate"));
        QFile o(old);
        QVERIFY(o.open(QIODevice::WriteOnly));
        o.write(QJsonDocument(root).toJson());
        o.close();
        press(b, Qt::Key_1);
        QCOMPARE(layoutOf(b)->arrangement(), ViewLayout::Arrangement::Only3D);
        QVERIFY2(b.sessionActions()->openSession(old, &error), qPrintable(error));
        QCOMPARE(layoutOf(b)->arrangement(), ViewLayout::Arrangement::Grid);
        QVERIFY(action(b, "actionLayoutGrid")->isChecked());
        QCOMPARE(shownViews(b), QList<int>({ 0, 1, 2, 3 }));
    }
};

PALPATE_GUI_TEST_MAIN(TestViewLayout)
#include "tst_viewlayout.moc"
