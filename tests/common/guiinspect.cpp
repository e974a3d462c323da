// SPDX-License-Identifier: MIT
#include "common/guiinspect.h"

#include <QCoreApplication>
#include <QSettings>

#include <cmath>

namespace palpate::test {

VolumePtr patternVolume(int n, double spacing, const glm::dvec3 &origin)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(n);
    g.spacing = glm::dvec3(spacing);
    g.origin = origin;
    VolumePtr v = Volume::create(g, VoxelType::UInt16);
    if (!v)
        return v;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i)
                v->setValue(i, j, k,
                    1000.0 + 400.0 * std::sin(i * 0.45) + 300.0 * std::cos(j * 0.37) + 200.0 * std::sin(k * 0.29 + 0.5)
                        + 3.0 * i);
    v->markModified();
    return v;
}

void isolateSettings(const QString &folder)
{
    QCoreApplication::setOrganizationName(QStringLiteral("PalpateTest"));
    QCoreApplication::setApplicationName(QStringLiteral("PalpateInspectTest"));
    QSettings::setDefaultFormat(QSettings::IniFormat);
    QSettings::setPath(QSettings::IniFormat, QSettings::UserScope, folder);
    QSettings().clear();
}

int differingPixels(const QImage &a, const QImage &b)
{
    if (a.size() != b.size())
        return a.width() * a.height();
    int n = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x)
            n += a.pixel(x, y) != b.pixel(x, y);
    return n;
}

} // namespace palpate::test
