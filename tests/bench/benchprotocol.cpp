// SPDX-License-Identifier: MIT
#include "benchprotocol.h"

#include "core/deform/deformationengine.h"
#include "render/offscreenrenderer.h"

#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace palpate::bench {

VolumePtr readProtocolRaw(const QString &path, QString *error)
{
    static const QRegularExpression re(QStringLiteral("_(\\d+)x(\\d+)x(\\d+)_([a-z0-9]+)\\.raw$"));
    const QRegularExpressionMatch m = re.match(QFileInfo(path).fileName());
    const auto type = m.hasMatch() ? voxelTypeFromName(m.captured(4)) : std::nullopt;
    if (!type) {
        *error = QStringLiteral("%1: name must look like name_WxHxD_type.raw").arg(path);
        return nullptr;
    }
    VolumeGeometry g;
    g.dims = glm::ivec3(m.captured(1).toInt(), m.captured(2).toInt(), m.captured(3).toInt());
    VolumePtr v = Volume::create(g, *type, error);
    if (!v)
        return nullptr;
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly) || f.size() != v->byteSize()
        || f.read(static_cast<char *>(v->data()), v->byteSize()) != v->byteSize()) {
        *error = QStringLiteral("%1: cannot read %2 bytes").arg(path).arg(v->byteSize());
        return nullptr;
    }
    v->markModified();
    return v;
}

TransferFunction protocolTf(double lo, double hi)
{
    // PROTOCOL.md: opacity (0,0) (0.2,0) (0.8,0.6) (1,0.6); colour at 0, 0.2, 0.5, 0.8, 1, linear in between.
    struct P
    {
        double s;
        glm::vec3 c;
    };
    const P colours[] = { { 0.0, { 0, 0, 0 } }, { 0.2, { 0.55f, 0.25f, 0.15f } }, { 0.5, { 0.9f, 0.6f, 0.35f } },
        { 0.8, { 1, 0.95f, 0.85f } }, { 1.0, { 1, 1, 1 } } };
    auto opacity = [](double s) { return s <= 0.2 ? 0.0 : (s >= 0.8 ? 0.6 : (s - 0.2) / 0.6 * 0.6); };
    std::vector<TfPoint> pts;
    for (const P &p : colours)
        pts.push_back({ lo + p.s * (hi - lo), p.c, opacity(p.s) });
    TransferFunction tf;
    tf.setPoints(pts);
    return tf;
}

Camera protocolCamera(const Volume &v)
{
    // VTK's bounds are the voxel centres [0, (n-1) * spacing]; ResetCamera's distance from their half diagonal.
    const glm::dvec3 extent = glm::dvec3(v.dims() - 1) * v.geometry().spacing;
    const glm::dvec3 centre = v.geometry().origin + 0.5 * extent;
    Camera c;
    c.viewAngleDeg = 30.0;
    c.focalPoint = centre;
    c.position = centre + glm::dvec3(0.0, 0.0, 0.5 * glm::length(extent) / std::sin(glm::radians(15.0)));
    c.viewUp = glm::dvec3(0.0, 1.0, 0.0);
    c.azimuth(30.0);
    c.elevation(20.0);
    c.orthogonalizeViewUp();
    return c;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

FrameTiming timeFrames(OffscreenRenderer &off, const Volume &volume, const RenderSettings &s, const TimingOptions &o)
{
    FrameTiming r;
    Camera cam = protocolCamera(volume);
    QString error;
    QElapsedTimer t;
    auto frame = [&]() {
        cam.azimuth(o.azimuthStep);
        cam.orthogonalizeViewUp();
        t.start();
        if (!off.draw(cam, s, &error))
            std::fprintf(stderr, "draw failed: %s\n", qPrintable(error));
        return double(t.nsecsElapsed()) * 1e-6;
    };
    t.start();
    off.draw(cam, s, &error); // first frame: shader compile, uploads
    r.firstMs = double(t.nsecsElapsed()) * 1e-6;
    for (int i = 0; i < o.warmup; ++i)
        frame();
    std::vector<double> all;
    for (int b = 0; b < o.repeats; ++b) {
        std::vector<double> times;
        QElapsedTimer block;
        block.start();
        while (int(times.size()) < o.frames) {
            times.push_back(frame());
            if (int(times.size()) >= o.minFrames && block.elapsed() > qint64(o.maxSeconds * 1000.0))
                break;
        }
        r.blockMedians.push_back(median(times));
        all.insert(all.end(), times.begin(), times.end());
    }
    r.medianMs = median(all);
    const auto [mn, mx] = std::minmax_element(all.begin(), all.end());
    r.minMs = all.empty() ? 0.0 : *mn;
    r.maxMs = all.empty() ? 0.0 : *mx;
    r.frames = int(all.size());
    return r;
}

std::vector<FrameTiming> timeFramesInterleaved(
    OffscreenRenderer &off, const Volume &volume, const std::vector<Arm> &arms, const TimingOptions &o)
{
    std::vector<FrameTiming> r(arms.size());
    std::vector<std::vector<double>> all(arms.size());
    Camera cam = protocolCamera(volume);
    QString error;
    QElapsedTimer t;
    auto draw = [&](std::size_t a) {
        OffscreenRenderer &o = arms[a].renderer ? *arms[a].renderer : off;
        o.renderer().setDisplacementField(arms[a].field);
        t.start();
        if (!o.draw(cam, arms[a].settings, &error))
            std::fprintf(stderr, "draw failed: %s\n", qPrintable(error));
        const double ms = double(t.nsecsElapsed()) * 1e-6;
        r[a].emptyBricks = o.renderer().emptyBrickFraction();
        return ms;
    };
    for (std::size_t a = 0; a < arms.size(); ++a)
        r[a].firstMs = draw(a);
    for (int i = 0; i < o.warmup; ++i) {
        cam.azimuth(o.azimuthStep);
        cam.orthogonalizeViewUp();
        for (std::size_t a = 0; a < arms.size(); ++a)
            draw(a);
    }
    for (int b = 0; b < o.repeats; ++b) {
        std::vector<std::vector<double>> times(arms.size());
        QElapsedTimer block;
        block.start();
        while (int(times[0].size()) < o.frames) {
            cam.azimuth(o.azimuthStep);
            cam.orthogonalizeViewUp();
            for (std::size_t a = 0; a < arms.size(); ++a)
                times[a].push_back(draw(a));
            if (int(times[0].size()) >= o.minFrames
                && block.elapsed() > qint64(o.maxSeconds * 1000.0 * double(arms.size())))
                break;
        }
        for (std::size_t a = 0; a < arms.size(); ++a) {
            r[a].blockMedians.push_back(median(times[a]));
            all[a].insert(all[a].end(), times[a].begin(), times[a].end());
        }
    }
    for (std::size_t a = 0; a < arms.size(); ++a) {
        r[a].medianMs = median(all[a]);
        const auto [mn, mx] = std::minmax_element(all[a].begin(), all[a].end());
        r[a].minMs = all[a].empty() ? 0.0 : *mn;
        r[a].maxMs = all[a].empty() ? 0.0 : *mx;
        r[a].frames = int(all[a].size());
    }
    return r;
}

DisplacementField userGrabs(
    const VolumeGeometry &geometry, int grabs, double radiusMm, double dragMm, QString *description)
{
    DeformationEngine engine(geometry, 32);
    const glm::dvec3 box = geometry.boxSizeMm();
    // In the tissue on the camera's side (+x, +y, +z of the centre), each dragged within the view plane.
    const glm::dvec3 points[] = { { 0.70, 0.60, 0.70 }, { 0.35, 0.60, 0.70 }, { 0.60, 0.30, 0.72 } };
    const glm::dvec3 dirs[] = { { 0.8, 0.6, 0.0 }, { -0.6, 0.8, 0.0 }, { 0.0, -0.6, 0.8 } };
    QStringList what;
    for (int i = 0; i < std::clamp(grabs, 0, 3); ++i) {
        const glm::dvec3 p = points[i] * box;
        engine.grab(p, radiusMm, dragMm * dirs[i]);
        what << QStringLiteral("(%1,%2,%3)").arg(p.x, 0, 'f', 0).arg(p.y, 0, 'f', 0).arg(p.z, 0, 'f', 0);
    }
    if (description)
        *description = QStringLiteral("%1 grab(s) of %2 mm, radius %3 mm, grid %4^3, at box mm %5")
                           .arg(grabs)
                           .arg(dragMm)
                           .arg(radiusMm)
                           .arg(engine.nodes().x)
                           .arg(what.join(QLatin1Char(' ')));
    return engine.field();
}

} // namespace palpate::bench
