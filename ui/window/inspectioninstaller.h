// SPDX-License-Identifier: MIT
#pragma once

namespace palpate {

class MainWindow;
class ViewLayout;

// Puts the inspection workspace into the main window with one call: the 2×2 view layout as the central widget
// (the window's VolumeView moves into it), the cursor read-out in the status bar, File ▸ sessions, recent
// files, export, preferences, View ▸ Layout and overlays, and drag and drop. Call at the end of the window's
// constructor, after its menus exist.
ViewLayout *installInspection(MainWindow *window);

} // namespace palpate
