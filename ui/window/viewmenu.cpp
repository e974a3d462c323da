// SPDX-License-Identifier: MIT
#include "ui/window/viewmenu.h"

#include "ui/views/volumeview.h"

#include <QAction>
#include <QActionGroup>
#include <QMenu>

namespace palpate {

namespace {

QAction *addToggle(QMenu *menu, const QString &text, const QString &name, bool checked, auto &&apply)
{
    QAction *a = menu->addAction(text);
    a->setObjectName(name);
    a->setCheckable(true);
    a->setChecked(checked);
    QObject::connect(a, &QAction::toggled, menu, apply);
    return a;
}

} // namespace

QMenu *createViewMenu(QWidget *parent, VolumeView *view)
{
    auto *menu = new QMenu(QObject::tr("&View"), parent);
    menu->setObjectName(QStringLiteral("viewMenu"));

    const struct
    {
        const char *text;
        const char *name;
        StandardView view;
        Qt::Key key;
    } standard[] = {
        { "&Anterior", "actionViewAnterior", StandardView::Anterior, Qt::Key_1 },
        { "&Posterior", "actionViewPosterior", StandardView::Posterior, Qt::Key_2 },
        { "&Left", "actionViewLeft", StandardView::Left, Qt::Key_3 },
        { "&Right", "actionViewRight", StandardView::Right, Qt::Key_4 },
        { "&Superior", "actionViewSuperior", StandardView::Superior, Qt::Key_5 },
        { "&Inferior", "actionViewInferior", StandardView::Inferior, Qt::Key_6 },
    };
    for (const auto &s : standard) {
        QAction *a = menu->addAction(QObject::tr(s.text), view, [view, v = s.view] { view->setStandardView(v); });
        a->setObjectName(QString::fromLatin1(s.name));
        a->setShortcut(QKeySequence(Qt::CTRL | s.key));
    }
    QAction *reset = menu->addAction(QObject::tr("Reset &Camera"), view, [view] { view->resetCamera(); });
    reset->setObjectName(QStringLiteral("actionResetCamera"));
    reset->setShortcut(QKeySequence(Qt::Key_Home));
    addToggle(menu, QObject::tr("&Orthographic Projection"), QStringLiteral("actionOrthographic"),
        view->camera().orthographic, [view](bool on) {
            view->camera().orthographic = on;
            view->cameraChanged();
        });
    menu->addSeparator();

    QMenu *blend = menu->addMenu(QObject::tr("&Blend Mode"));
    blend->setObjectName(QStringLiteral("blendMenu"));
    auto *group = new QActionGroup(blend);
    const struct
    {
        const char *text;
        const char *name;
        BlendMode mode;
    } modes[] = {
        { "&Composite", "actionBlendComposite", BlendMode::Composite },
        { "&Maximum Intensity (MIP)", "actionBlendMip", BlendMode::Maximum },
        { "M&inimum Intensity (MinIP)", "actionBlendMinip", BlendMode::Minimum },
        { "&Average", "actionBlendAverage", BlendMode::Average },
        { "&Isosurface", "actionBlendIso", BlendMode::Isosurface },
    };
    for (const auto &m : modes) {
        QAction *a = blend->addAction(QObject::tr(m.text));
        a->setObjectName(QString::fromLatin1(m.name));
        a->setCheckable(true);
        a->setChecked(view->renderSettings().blendMode == m.mode);
        group->addAction(a);
        QObject::connect(a, &QAction::triggered, view, [view, mode = m.mode] {
            view->renderSettings().blendMode = mode;
            view->applySettings();
        });
    }

    auto setting = [view](auto member) {
        return [view, member](bool on) {
            view->renderSettings().*member = on;
            view->applySettings();
        };
    };
    const RenderSettings &rs = view->renderSettings();
    QAction *shading = addToggle(
        menu, QObject::tr("&Shading"), QStringLiteral("actionShading"), rs.shading, setting(&RenderSettings::shading));
    shading->setShortcut(QKeySequence(Qt::Key_L));
    addToggle(
        menu, QObject::tr("Ray &Jitter"), QStringLiteral("actionJitter"), rs.jitter, setting(&RenderSettings::jitter));
    addToggle(menu, QObject::tr("&Empty-Space Skipping"), QStringLiteral("actionSkipping"), rs.emptySpaceSkipping,
        setting(&RenderSettings::emptySpaceSkipping));
    return menu;
}

} // namespace palpate
