// SPDX-License-Identifier: MIT
#pragma once

class QMenu;

namespace palpate {

class ViewLayout;

// View ▸ Layout: the four arrangements of the views (Ctrl+Alt+1…4, exclusive and checked), maximising the view
// under the mouse cursor (M; M again restores), and maximising a named view (Alt+1…4; Alt+0 restores).
QMenu *addLayoutMenu(QMenu *viewMenu, ViewLayout *layout);

} // namespace palpate
