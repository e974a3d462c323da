// SPDX-License-Identifier: MIT
// palpate-bench interact: latency from a mouse move to the updated frame on screen while the user drags tissue.
//   palpate-bench interact [--volume SOURCE] [--tool grab|push|rotate] [--moves N] [--width W --height H] [--radius MM]
//   [--grid N]
//                          [--layout 2x2|3d|3d-column|slices]
// A W x H main window (default 1024 x 768) in the given View > Layout arrangement (default 2x2) on the volume
// (default the 256^3 Shepp-Logan phantom) in Grab mode; the 3D view's own pixel size is printed with the results; a
// press on the tissue under the centre of the view, then N mouse moves (real QMouseEvents sent to the view, through its
// event() and the tool), each timed from the event to the next QOpenGLWidget::frameSwapped (the frame holding the
// change, composed and swapped). Also split out: the time in the event handler (pick at the press; revert + ChainMail
// on moves), and the renderer's GPU time of the frame.
#include "benchregistry.h"

#include "ui/tools/toolcontroller.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include <QApplication>
#include <QElapsedTimer>
#include <QEventLoop>
#include <QMouseEvent>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

namespace palpate::bench {
namespace {

struct Stats
{
    double median = 0.0, p95 = 0.0, mean = 0.0, max = 0.0;
};

Stats stats(std::vector<double> v)
{
    Stats s;
    if (v.empty())
        return s;
    std::sort(v.begin(), v.end());
    s.median = v[v.size() / 2];
    s.p95 = v[std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size()))) - 1)];
    for (double x : v)
        s.mean += x;
    s.mean /= double(v.size());
    s.max = v.back();
    return s;
}

// Runs the event loop until the view swaps a frame (or timeoutMs passes); false on timeout.
bool waitForSwap(VolumeView *view, int timeoutMs = 10000)
{
    QEventLoop loop;
    bool swapped = false;
    const auto c = QObject::connect(view, &QOpenGLWidget::frameSwapped, &loop, [&] {
        swapped = true;
        loop.quit();
    });
    QTimer::singleShot(timeoutMs, &loop, &QEventLoop::quit);
    loop.exec();
    QObject::disconnect(c);
    return swapped;
}

void send(VolumeView *view, QEvent::Type type, const QPointF &pos, Qt::MouseButtons buttons)
{
    QMouseEvent e(type, pos, view->mapToGlobal(pos), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton, buttons,
        Qt::NoModifier);
    QApplication::sendEvent(view, &e);
}

int runInteract(const QStringList &args)
{
    QString source = QStringLiteral("phantom:shepp-logan");
    QString tool = QStringLiteral("grab");
    int moves = 60, width = 1024, height = 768;
    double radius = 0.0;
    int grid = 0;
    ViewLayout::Arrangement arrangement = ViewLayout::Arrangement::Grid;
    for (int i = 0; i + 1 < args.size(); i += 2) {
        const QString &k = args[i], &v = args[i + 1];
        if (k == u"--volume")
            source = v;
        else if (k == u"--tool")
            tool = v;
        else if (k == u"--moves")
            moves = std::max(5, v.toInt());
        else if (k == u"--width")
            width = v.toInt();
        else if (k == u"--height")
            height = v.toInt();
        else if (k == u"--radius")
            radius = v.toDouble();
        else if (k == u"--grid")
            grid = v.toInt();
        else if (k == u"--layout") {
            const auto a = ViewLayout::arrangementNamed(v);
            if (!a) {
                std::fprintf(stderr, "unknown layout %s (2x2, 3d, 3d-column, slices)\n", qPrintable(v));
                return 2;
            }
            arrangement = *a;
        } else {
            std::fprintf(stderr, "unknown option %s\n", qPrintable(k));
            return 2;
        }
    }
    if (arrangement == ViewLayout::Arrangement::SlicesOnly) {
        std::fprintf(stderr, "the slices layout shows no 3D view to drag in\n");
        return 2;
    }
    MainWindow window;
    window.viewLayout()->setArrangement(arrangement);
    if (grid > 0) // as Preferences would: the grid a newly opened volume gets
        window.workspace()->setDefaultGridNodes(grid);
    window.resize(width, height);
    window.show();
    const LoadResult loaded = window.openVolumeQuietly(source);
    if (!loaded.ok()) {
        std::fprintf(stderr, "cannot open %s: %s\n", qPrintable(source), qPrintable(loaded.message()));
        return 1;
    }
    VolumeView *view = window.volumeView();
    ToolController *tools = window.toolController();
    // rotate: the same drag orbiting the camera, for the render cost of the interactive level of detail alone.
    const bool rotate = tool == u"rotate";
    tools->setTool(rotate     ? ToolController::Tool::Rotate
            : tool == u"push" ? ToolController::Tool::Push
                              : ToolController::Tool::Grab);
    if (radius > 0.0)
        tools->setRadiusMm(radius);
    for (int i = 0; i < 3; ++i) { // the first frames upload the volume and compile shaders
        view->update();
        if (!waitForSwap(view, 60000)) {
            std::fprintf(stderr, "the view never swapped a frame (no GL?)\n");
            return 1;
        }
    }
    double gpuMs = -1.0, paintedAt = -1.0;
    QElapsedTimer t;
    QObject::connect(view, &VolumeView::frameRendered, view, [&](double ms) {
        gpuMs = ms;
        paintedAt = double(t.nsecsElapsed()) * 1e-6; // paintGL done: the rest is composition and swap
    });

    const QPointF start = QRectF(view->rect()).center();
    t.start();
    send(view, QEvent::MouseButtonPress, start, Qt::LeftButton);
    const double pressMs = double(t.nsecsElapsed()) * 1e-6;
    if (!rotate && !tools->strokeActive()) {
        std::fprintf(stderr, "nothing visible under the centre of the view\n");
        return 1;
    }
    waitForSwap(view);
    std::vector<double> latency, handler, gpu, painted;
    for (int i = 1; i <= moves; ++i) {
        // Along an arc, 3 px per move, as a steady hand drags.
        const double a = 0.05 * i;
        const QPointF pos = start + QPointF(3.0 * i * std::cos(a), -1.5 * i * std::sin(a));
        gpuMs = paintedAt = -1.0;
        t.restart();
        send(view, QEvent::MouseMove, pos, Qt::LeftButton);
        const double h = double(t.nsecsElapsed()) * 1e-6;
        if (!waitForSwap(view)) {
            std::fprintf(stderr, "move %d: no frame within 10 s\n", i);
            return 1;
        }
        latency.push_back(double(t.nsecsElapsed()) * 1e-6);
        handler.push_back(h);
        if (gpuMs >= 0.0)
            gpu.push_back(gpuMs);
        if (paintedAt >= 0.0)
            painted.push_back(paintedAt);
    }
    const double lodResolution = view->levelOfDetail().resolutionScale();
    const double lodSample = view->levelOfDetail().sampleScale();
    t.restart();
    send(view, QEvent::MouseButtonRelease, start, Qt::NoButton);
    waitForSwap(view);
    const double refineMs = double(t.nsecsElapsed()) * 1e-6;
    const double resampleMs = view->renderer().lastResampleMs();
    const bool resampled = view->renderer().lastFrameResampled();

    const Stats l = stats(latency), hs = stats(handler), g = stats(gpu), p = stats(painted);
    const glm::ivec3 d = window.workspace()->volume()->dims();
    const glm::ivec3 n = window.workspace()->deformation().nodes();
    const QSize px = view->size() * view->devicePixelRatioF();
    std::printf("interact: %s %dx%dx%d, grid %dx%dx%d, %s radius %.1f mm, window %dx%d, layout %s (3D view %dx%d px), "
                "%d moves\n",
        qPrintable(source), d.x, d.y, d.z, n.x, n.y, n.z, qPrintable(tool), tools->radiusMm(), width, height,
        qPrintable(ViewLayout::arrangementName(arrangement)), px.width(), px.height(), moves);
    std::printf("  interactive level of detail at the end: resolution scale %.3f, sample scale %.2f\n", lodResolution,
        lodSample);
    std::printf("  move -> frame swapped  median %7.1f ms  p95 %7.1f ms  mean %7.1f  max %7.1f\n", l.median, l.p95,
        l.mean, l.max);
    std::printf("  event handler          median %7.1f ms  p95 %7.1f ms  (revert + ChainMail)\n", hs.median, hs.p95);
    std::printf("  move -> paintGL done   median %7.1f ms  p95 %7.1f ms\n", p.median, p.p95);
    std::printf(
        "  renderer GPU time      median %7.1f ms  p95 %7.1f ms  (%zu frames timed)\n", g.median, g.p95, gpu.size());
    if (resampled)
        std::printf(
            "  press (pick)           %7.1f ms;  release -> refined frame %7.1f ms (resampled: %.1f ms of it)\n",
            pressMs, refineMs, resampleMs);
    else
        std::printf("  press (pick)           %7.1f ms;  release -> refined frame %7.1f ms\n", pressMs, refineMs);
    return 0;
}

const bool registered = registerCommand(QStringLiteral("interact"),
    QStringLiteral("mouse-move to frame latency of a grab drag in the main window"), runInteract);

} // namespace
} // namespace palpate::bench
