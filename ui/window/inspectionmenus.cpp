// SPDX-License-Identifier: MIT
#include "ui/window/inspectionmenus.h"

#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/preferences.h"
#include "ui/window/preferencesdialog.h"
#include "ui/window/workspace.h"

#include <QAction>
#include <QMenu>

namespace palpate {

void applyPreferences(const Preferences &p, Workspace *ws, VolumeView *view)
{
    ws->setDefaultGridNodes(p.gridNodes);
    RenderSettings s = view->renderSettings();
    s.targetFrameMs = p.targetFrameMs;
    s.inverseIterations = p.inverseIterations;
    s.background = glm::vec3(float(p.background.redF()), float(p.background.greenF()), float(p.background.blueF()));
    view->setRenderSettings(s);
}

QMenu *addOverlaysMenu(QMenu *viewMenu, ViewLayout *layout)
{
    QMenu *m = viewMenu->addMenu(QObject::tr("O&verlays"));
    m->setObjectName(QStringLiteral("overlaysMenu"));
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
    return m;
}

QAction *createPreferencesAction(QWidget *window, Workspace *workspace, VolumeView *view)
{
    auto *prefs = new QAction(QObject::tr("&Preferences…"), window);
    prefs->setObjectName(QStringLiteral("actionPreferences"));
    prefs->setShortcut(QKeySequence::Preferences);
    prefs->setMenuRole(QAction::PreferencesRole);
    QObject::connect(prefs, &QAction::triggered, window, [window, workspace, view] {
        PreferencesDialog dialog(Preferences::load(), window);
        if (dialog.exec() != QDialog::Accepted)
            return;
        const Preferences p = dialog.preferences();
        p.save();
        applyPreferences(p, workspace, view);
    });
    return prefs;
}

} // namespace palpate
