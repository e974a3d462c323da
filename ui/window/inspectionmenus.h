// SPDX-License-Identifier: MIT
#pragma once

class QAction;
class QMenu;
class QWidget;

namespace palpate {

struct Preferences;
class ViewLayout;
class VolumeView;
class Workspace;

// Menu entries of the inspection layout that MainWindow builds into its menus.

// View ▸ Overlays on the slice views: the displacement heat map, the fold-over warning.
QMenu *addOverlaysMenu(QMenu *viewMenu, ViewLayout *layout);
// File ▸ Preferences…: the dialog; accepted preferences are saved and applied at once.
QAction *createPreferencesAction(QWidget *window, Workspace *workspace, VolumeView *view);
// Grid size for new volumes, the 3D view's frame target, inverse iterations and background.
void applyPreferences(const Preferences &preferences, Workspace *workspace, VolumeView *view);

} // namespace palpate
