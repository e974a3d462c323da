// SPDX-License-Identifier: MIT
// palpate-bench slice: the CPU slice resampling of the slice views on a 256³ volume.
//   palpate-bench slice [--size WxH] [--quick]
// Cases: a full slice with no deformation (the inverse is skipped), after a grab (k = 1 and the default 3), with
// the heat-map and fold overlays, and the partial update a grab step triggers (the pixels of its dirty box).
#include "benchregistry.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "render/sliceresampler.h"
#include "ui/views/sliceview.h"

#include <QElapsedTimer>
#include <QThreadPool>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

using namespace palpate;

VolumePtr volume256()
{
    VolumeGeometry g;
    g.dims = glm::ivec3(256);
    g.spacing = glm::dvec3(0.8);
    VolumePtr v = Volume::create(g, VoxelType::Int16);
    if (!v)
        return v;
    auto *d = v->dataAs<std::int16_t>();
    for (int k = 0; k < 256; ++k)
        for (int j = 0; j < 256; ++j)
            for (int i = 0; i < 256; ++i)
                d[v->linearIndex(i, j, k)] = std::int16_t(500.0 * std::sin(i * 0.11) * std::cos(j * 0.07) + 3 * k);
    v->markModified();
    return v;
}

struct Timing
{
    double medianMs = 0.0;
    double minMs = 0.0;
    int samples = 0;
};

template<typename F> Timing measure(F &&f, bool quick)
{
    std::vector<double> ms;
    QElapsedTimer total;
    total.start();
    const int maxSamples = quick ? 5 : 25;
    while (int(ms.size()) < maxSamples && (ms.size() < 3 || total.elapsed() < (quick ? 500 : 3000))) {
        QElapsedTimer t;
        t.start();
        f();
        ms.push_back(double(t.nsecsElapsed()) * 1e-6);
    }
    std::sort(ms.begin(), ms.end());
    return { ms[ms.size() / 2], ms.front(), int(ms.size()) };
}

void report(const char *what, const QSize &size, const Timing &t)
{
    std::printf("%-44s %4dx%-4d median %8.2f ms  min %8.2f ms  (%d runs)\n", what, size.width(), size.height(),
        t.medianMs, t.minMs, t.samples);
}

int runSlice(const QStringList &args)
{
    QSize size(512, 512);
    bool quick = false;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--size") && i + 1 < args.size()) {
            const QStringList wh = args[++i].split(QLatin1Char('x'));
            if (wh.size() == 2)
                size = QSize(wh[0].toInt(), wh[1].toInt());
        } else if (args[i] == QLatin1String("--quick")) {
            quick = true;
        }
    }
    if (size.isEmpty()) {
        std::fprintf(stderr, "slice: --size must be WxH\n");
        return 2;
    }
    const VolumePtr v = volume256();
    if (!v) {
        std::fprintf(stderr, "slice: cannot allocate the 256^3 volume\n");
        return 1;
    }
    const VolumeGeometry &g = v->geometry();
    std::printf("palpate-bench slice: 256^3 int16, %d threads\n", QThreadPool::globalInstance()->maxThreadCount());

    // An axial slice through the centre that covers the box, as the view places it.
    const glm::dvec3 box = g.boxSizeMm();
    const double mmPerPixel = 1.04 * std::max(box.x / size.width(), box.y / size.height());
    SliceFrame frame;
    const glm::dvec3 centre = DeformationGrid::lpsFromBoxMm(g, box * 0.5);
    frame.right = glm::dvec3(mmPerPixel, 0, 0);
    frame.down = glm::dvec3(0, mmPerPixel, 0);
    frame.origin = centre - 0.5 * (size.width() - 1) * frame.right - 0.5 * (size.height() - 1) * frame.down;
    QImage img(size, QImage::Format_ARGB32);
    SliceStyle style;
    style.window = 1500;
    style.level = 300;

    DeformationEngine engine(g, 32);
    report("no deformation (inverse skipped)", size,
        measure([&] { SliceResampler(*v, &engine.field(), 3).render(img, img.rect(), frame, style); }, quick));

    // One grab stroke of several steps, as a drag in the 3D view makes it.
    const glm::dvec3 grabAt = box * 0.5;
    DeformationDelta last;
    for (int step = 0; step < 8; ++step)
        last = engine.grab(grabAt, 15.0, glm::dvec3(1.0, 0.5, 0.0));
    std::printf("field %dx%dx%d nodes, max |u| %.1f mm\n", engine.nodes().x, engine.nodes().y, engine.nodes().z,
        double(engine.field().maxMagnitude()));
    for (int k : { 1, 3 }) {
        const QByteArray what = QByteArray("deformed, full slice, k = ") + QByteArray::number(k);
        report(what.constData(), size,
            measure([&] { SliceResampler(*v, &engine.field(), k).render(img, img.rect(), frame, style); }, quick));
    }
    const QByteArray coarseWhat = QByteArray("deformed, full slice, k = 3, interactive step ")
        + QByteArray::number(SliceView::kInteractiveStep);
    report(coarseWhat.constData(), size,
        measure(
            [&] {
                SliceResampler(*v, &engine.field(), 3)
                    .render(img, img.rect(), frame, style, SliceView::kInteractiveStep);
            },
            quick));
    SliceStyle overlays = style;
    overlays.heatMap = overlays.foldWarning = true;
    report("deformed, full slice, k = 3, heat + fold", size,
        measure([&] { SliceResampler(*v, &engine.field(), 3).render(img, img.rect(), frame, overlays); }, quick));

    // The partial update of one grab step: the cells around its dirty nodes, grown by the largest displacement.
    const glm::dvec3 h = engine.field().nodeSpacingMm();
    const double pad = double(engine.field().maxMagnitude()) + glm::length(g.spacing);
    const glm::dvec3 lo = glm::dvec3(last.dirtyMin - 1) * h - pad, hi = glm::dvec3(last.dirtyMax + 1) * h + pad;
    auto toPixel = [&](const glm::dvec3 &b) {
        const glm::dvec3 d = DeformationGrid::lpsFromBoxMm(g, b) - frame.origin;
        return QPoint(int(std::floor(d.x / mmPerPixel)), int(std::floor(d.y / mmPerPixel)));
    };
    const QRect dirty = QRect(toPixel(lo), toPixel(hi)).normalized().adjusted(-2, -2, 2, 2).intersected(img.rect());
    const QByteArray what = QByteArray("one grab step, dirty rect ") + QByteArray::number(dirty.width()) + "x"
        + QByteArray::number(dirty.height());
    report(what.constData(), size,
        measure([&] { SliceResampler(*v, &engine.field(), 3).render(img, dirty, frame, style); }, quick));
    report("  the same, interactive step", size,
        measure(
            [&] {
                SliceResampler(*v, &engine.field(), 3).render(img, dirty, frame, style, SliceView::kInteractiveStep);
            },
            quick));
    report("one grab step itself (ChainMail, for scale)", size,
        measure([&] { engine.grab(grabAt, 15.0, glm::dvec3(0.2, 0.0, 0.0)); }, quick));
    return 0;
}

const bool registered = palpate::bench::registerCommand(
    QStringLiteral("slice"), QStringLiteral("CPU slice resampling of the slice views (256^3)"), runSlice);

} // namespace
