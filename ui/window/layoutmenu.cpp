// SPDX-License-Identifier: MIT
#include "ui/window/layoutmenu.h"

#include "ui/views/viewlayout.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>

namespace palpate {

QMenu *addLayoutMenu(QMenu *viewMenu, ViewLayout *layout)
{
    QMenu *m = viewMenu->addMenu(QObject::tr("La&yout"));
    m->setObjectName(QStringLiteral("layoutMenu"));

    using Arrangement = ViewLayout::Arrangement;
    const struct
    {
        const char *text;
        const char *name;
        Arrangement arrangement;
        Qt::Key key;
    } arrangements[] = {
        { "&3D Only", "actionLayout3D", Arrangement::Only3D, Qt::Key_1 },
        { "&2×2", "actionLayoutGrid", Arrangement::Grid, Qt::Key_2 },
        { "3D &Large, Slices in a Column", "actionLayoutColumn", Arrangement::Column, Qt::Key_3 },
        { "S&lices Only", "actionLayoutSlices", Arrangement::SlicesOnly, Qt::Key_4 },
    };
    auto *group = new QActionGroup(m);
    for (const auto &it : arrangements) {
        QAction *a = m->addAction(QObject::tr(it.text));
        a->setObjectName(QString::fromLatin1(it.name));
        a->setCheckable(true);
        a->setChecked(layout->arrangement() == it.arrangement);
        a->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | it.key));
        group->addAction(a);
        // Choosing the arrangement already shown still ends a maximised view.
        QObject::connect(
            a, &QAction::triggered, layout, [layout, arr = it.arrangement] { layout->setArrangement(arr); });
        QObject::connect(layout, &ViewLayout::arrangementChanged, a,
            [a, arr = it.arrangement](ViewLayout::Arrangement now) { a->setChecked(now == arr); });
    }
    m->addSeparator();

    QAction *underMouse = m->addAction(QObject::tr("&Maximise View Under Cursor / Restore"), layout,
        [layout] { layout->toggleMaximisedUnderMouse(); });
    underMouse->setObjectName(QStringLiteral("actionMaximiseUnderCursor"));
    underMouse->setShortcut(QKeySequence(Qt::Key_M));
    const struct
    {
        const char *text;
        const char *name;
        int index;
        Qt::Key key;
    } items[] = {
        { "&Restore Layout", "actionShowAllViews", -1, Qt::Key_0 },
        { "Maximise 3D &View", "actionMaximise3D", ViewLayout::View3D, Qt::Key_1 },
        { "Maximise A&xial View", "actionMaximiseAxial", ViewLayout::ViewAxial, Qt::Key_2 },
        { "Maximise &Coronal View", "actionMaximiseCoronal", ViewLayout::ViewCoronal, Qt::Key_3 },
        { "Maximise &Sagittal View", "actionMaximiseSagittal", ViewLayout::ViewSagittal, Qt::Key_4 },
    };
    for (const auto &it : items) {
        QAction *a = m->addAction(QObject::tr(it.text), layout, [layout, i = it.index] {
            if (i < 0)
                layout->setMaximised(-1);
            else
                layout->toggleMaximised(i);
        });
        a->setObjectName(QString::fromLatin1(it.name));
        a->setShortcut(QKeySequence(Qt::ALT | it.key));
    }
    return m;
}

} // namespace palpate
