// SPDX-License-Identifier: MIT
#pragma once

class QMenu;
class QWidget;

namespace palpate {

class VolumeView;

// View ▸ standard views, camera reset, projection, blend mode and the render switches of the 3D view.
QMenu *createViewMenu(QWidget *parent, VolumeView *view);

} // namespace palpate
