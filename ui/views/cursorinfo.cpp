// SPDX-License-Identifier: MIT
#include "ui/views/cursorinfo.h"

#include "render/sliceresampler.h"

#include <cmath>

namespace palpate {

namespace {

glm::ivec3 nearestIndex(const VolumeGeometry &g, const glm::dvec3 &lps)
{
    const glm::dvec3 i = g.physicalToIndex(lps);
    return { int(std::lround(i.x)), int(std::lround(i.y)), int(std::lround(i.z)) };
}

bool inside(const glm::ivec3 &i, const glm::ivec3 &n)
{
    return glm::all(glm::greaterThanEqual(i, glm::ivec3(0))) && glm::all(glm::lessThan(i, n));
}

QString part(const QString &what, const glm::dvec3 &p, const glm::ivec3 &i, const std::optional<double> &v)
{
    return QObject::tr("%1 (%2, %3, %4) mm [%5, %6, %7] %8")
        .arg(what)
        .arg(p.x, 0, 'f', 1)
        .arg(p.y, 0, 'f', 1)
        .arg(p.z, 0, 'f', 1)
        .arg(i.x)
        .arg(i.y)
        .arg(i.z)
        .arg(v ? QString::number(*v, 'g', 6) : QObject::tr("outside"));
}

} // namespace

CursorInfo::CursorInfo(QWidget *parent) : QLabel(parent)
{
    setObjectName(QStringLiteral("cursorInfoLabel"));
    setTextInteractionFlags(Qt::TextSelectableByMouse);
}

CursorSample CursorInfo::sample(
    const Volume &volume, const DisplacementField *field, int inverseIterations, const glm::dvec3 &deformedLps)
{
    const VolumeGeometry &g = volume.geometry();
    const SliceResampler resampler(volume, field, inverseIterations);
    CursorSample s;
    s.deformedLps = deformedLps;
    s.deformedIndex = nearestIndex(g, deformedLps);
    s.deformedValue = resampler.deformedValue(deformedLps);
    s.restLps = resampler.restPosition(deformedLps);
    s.restIndex = nearestIndex(g, s.restLps);
    if (inside(s.restIndex, g.dims))
        s.restValue = volume.value(s.restIndex.x, s.restIndex.y, s.restIndex.z);
    return s;
}

QString CursorInfo::format(const CursorSample &s)
{
    return part(tr("Deformed"), s.deformedLps, s.deformedIndex, s.deformedValue) + QStringLiteral("   ")
        + part(tr("Rest"), s.restLps, s.restIndex, s.restValue);
}

} // namespace palpate
