// SPDX-License-Identifier: MIT
#include "ui/window/preferences.h"

#include "core/pacs/pacsserversettings.h"

#include <QSettings>

namespace palpate {

Preferences Preferences::load()
{
    QSettings s;
    return load(s);
}

void Preferences::save() const
{
    QSettings s;
    save(s);
}

Preferences Preferences::load(QSettings &s)
{
    Preferences p;
    const Preferences d;
    s.beginGroup(QStringLiteral("preferences"));
    p.gridNodes = s.value(QStringLiteral("gridNodes"), d.gridNodes).toInt();
    p.targetFrameMs = s.value(QStringLiteral("targetFrameMs"), d.targetFrameMs).toDouble();
    // Its own key: the older "inverseIterations" counted fixed-point steps, which need about three times as many.
    p.inverseIterations = s.value(QStringLiteral("inverseNewtonIterations"), d.inverseIterations).toInt();
    p.background = QColor(s.value(QStringLiteral("background"), d.background.name()).toString());
    s.endGroup();
    if (p.gridNodes < 4 || p.gridNodes > 128)
        p.gridNodes = d.gridNodes;
    if (!(p.targetFrameMs >= 5.0 && p.targetFrameMs <= 1000.0))
        p.targetFrameMs = d.targetFrameMs;
    if (p.inverseIterations < 1 || p.inverseIterations > 16)
        p.inverseIterations = d.inverseIterations;
    if (!p.background.isValid())
        p.background = d.background;
    p.pacsServers = PacsServerSettings::load(s);
    return p;
}

void Preferences::save(QSettings &s) const
{
    s.beginGroup(QStringLiteral("preferences"));
    s.setValue(QStringLiteral("gridNodes"), gridNodes);
    s.setValue(QStringLiteral("targetFrameMs"), targetFrameMs);
    s.setValue(QStringLiteral("inverseNewtonIterations"), inverseIterations);
    s.setValue(QStringLiteral("background"), background.name());
    s.endGroup();
    PacsServerSettings::save(s, pacsServers);
}

} // namespace palpate
