// SPDX-License-Identifier: MIT
#include "ui/window/inspectioninstaller.h"

#include "ui/views/cursorinfo.h"
#include "ui/files/filedrophandler.h"
#include "ui/window/mainwindow.h"
#include "ui/window/preferencesdialog.h"
#include "ui/files/recentfiles.h"
#include "ui/files/screenshotaction.h"
#include "ui/files/sessionactions.h"
#include "ui/views/sliceview.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/workspace.h"

#include <QAction>
#include <QMenu>
#include <QMenuBar>
#include <QStatusBar>

namespace palpate {

namespace {

void applyPreferences(const Preferences &p, Workspace *ws, VolumeView *view)
{
    ws->setDefaultGridNodes(p.gridNodes);
    RenderSettings s = view->renderSettings();
    s.targetFrameMs = p.targetFrameMs;
    s.inverseIterations = p.inverseIterations;
    s.background = glm::vec3(float(p.background.redF()), float(p.background.greenF()), float(p.background.blueF()));
    view->setRenderSettings(s);
}

void addLayoutMenu(QMenu *viewMenu, ViewLayout *layout)
{
    QMenu *m = viewMenu->addMenu(QObject::tr("Layout && &Overlays"));
    m->setObjectName(QStringLiteral("layoutMenu"));
    const struct
    {
        const char *text;
        const char *name;
        int index;
        Qt::Key key;
    } items[] = {
        { "Show &All Views", "actionShowAllViews", -1, Qt::Key_0 },
        { "Maximise &3D View", "actionMaximise3D", ViewLayout::View3D, Qt::Key_1 },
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
    m->addSeparator();
    QAction *heat = m->addAction(QObject::tr("Displacement &Heat Map"));
    heat->setObjectName(QStringLiteral("actionHeatMap"));
    heat->setCheckable(true);
    heat->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_H));
    QObject::connect(heat, &QAction::toggled, layout, &ViewLayout::setHeatMap);
    QAction *fold = m->addAction(QObject::tr("&Fold-Over Warning (det J ≤ 0)"));
    fold->setObjectName(QStringLiteral("actionFoldWarning"));
    fold->setCheckable(true);
    fold->setShortcut(QKeySequence(Qt::CTRL | Qt::ALT | Qt::Key_J));
    QObject::connect(fold, &QAction::toggled, layout, &ViewLayout::setFoldWarning);
}

} // namespace

ViewLayout *installInspection(MainWindow *window)
{
    Workspace *ws = window->workspace();
    VolumeView *view = window->volumeView();
    window->takeCentralWidget(); // the VolumeView; the layout re-parents it
    auto *layout = new ViewLayout(view, ws, window);
    window->setCentralWidget(layout);

    auto *info = new CursorInfo(window);
    window->statusBar()->addWidget(info, 2);
    for (SliceOrientation o : { SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal }) {
        SliceView *s = layout->sliceView(o);
        QObject::connect(s, &SliceView::cursorMoved, info, [ws, s, info](const glm::dvec3 &lps) {
            if (const ConstVolumePtr v = ws->volume())
                info->showSample(CursorInfo::sample(*v, &ws->deformation().field(), s->inverseIterations(), lps));
        });
        QObject::connect(s, &SliceView::cursorLeft, info, &CursorInfo::clearSample);
    }

    auto *sessions = new SessionActions(window, layout);
    auto *recent = new RecentFiles(window);
    QMenu *file = window->findChild<QMenu *>(QStringLiteral("fileMenu"));
    QAction *quit = window->findChild<QAction *>(QStringLiteral("actionQuit"));
    if (file) {
        QAction *before = quit && file->actions().contains(quit) ? quit : nullptr;
        file->insertMenu(before, recent->createMenu(file));
        file->insertSeparator(before);
        sessions->addTo(file, before);
        file->insertSeparator(before);
        file->insertAction(before, new ScreenshotAction(layout, ws, window));
        auto *prefs = new QAction(QObject::tr("&Preferences…"), window);
        prefs->setObjectName(QStringLiteral("actionPreferences"));
        prefs->setShortcut(QKeySequence::Preferences);
        prefs->setMenuRole(QAction::PreferencesRole);
        QObject::connect(prefs, &QAction::triggered, window, [window, ws, view] {
            PreferencesDialog dialog(Preferences::load(), window);
            if (dialog.exec() != QDialog::Accepted)
                return;
            const Preferences p = dialog.preferences();
            p.save();
            applyPreferences(p, ws, view);
        });
        file->insertAction(before, prefs);
        file->insertSeparator(before);
    }
    if (QMenu *viewMenu = window->findChild<QMenu *>(QStringLiteral("viewMenu"))) {
        viewMenu->addSeparator();
        addLayoutMenu(viewMenu, layout);
    }

    auto openPath = [window, sessions](const QString &path) {
        if (FileDropHandler::isSessionPath(path))
            sessions->openSessionInteractively(path);
        else
            window->openVolume(path);
    };
    QObject::connect(recent, &RecentFiles::openRequested, window, openPath);
    QObject::connect(ws, &Workspace::volumeChanged, recent, [ws, recent] { recent->add(ws->source()); });
    QObject::connect(sessions, &SessionActions::sessionOpened, recent, &RecentFiles::add);
    QObject::connect(sessions, &SessionActions::sessionSaved, recent, &RecentFiles::add);
    new FileDropHandler(
        window, [window](const QString &p) { window->openVolume(p); },
        [sessions](const QString &p) { sessions->openSessionInteractively(p); });

    applyPreferences(Preferences::load(), ws, view);
    return layout;
}

} // namespace palpate
