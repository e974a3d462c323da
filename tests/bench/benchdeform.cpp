// SPDX-License-Identifier: MIT
// palpate-bench deform: the time of one ChainMail grab step against grid size, volume size and drag length,
// then the render cost of a user's deformation under ../shared/bench/PROTOCOL.md (deformation off and on
// back to back, shading off and on), and the time and accuracy of exporting that deformation's inverse field.
//   palpate-bench deform [--outdir DIR] [--quick] [--raw name_WxHxD_type.raw] [--grabs 1] [--frames 15] [--iterations
//   3] [--no-split] [--no-render] [--no-grab]
// Both volumes span the same 256 mm box (64^3 at 4 mm, 512^3 at 0.5 mm), so any difference between them would
// be a cost of the volume's size: the node stiffness is sampled from the volume once per grid, never per grab.
#include "benchprotocol.h"
#include "benchregistry.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/inversedisplacement.h"
#include "core/raycast/deformedsampling.h"
#include "render/offscreenrenderer.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

namespace {

using namespace palpate;

VolumePtr phantom(int n)
{
    VolumeGeometry g;
    g.dims = glm::ivec3(n);
    g.spacing = glm::dvec3(256.0 / n);
    QString err;
    VolumePtr v = Volume::create(g, VoxelType::UInt8, &err);
    if (!v) {
        std::fprintf(stderr, "cannot make a %d^3 phantom: %s\n", n, qPrintable(err));
        return v;
    }
    // A soft ball in air: values vary, the stiffness curve below maps all of them to the same soft tissue.
    auto *p = v->dataAs<std::uint8_t>();
    const double c = 0.5 * (n - 1), r2 = 0.16 * n * n;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) {
                const double d2 = (i - c) * (i - c) + (j - c) * (j - c) + (k - c) * (k - c);
                p[v->linearIndex(i, j, k)] = std::uint8_t(d2 < r2 ? 100 + (i + j + k) % 50 : 5);
            }
    v->markModified();
    return v;
}

struct Stats
{
    double median = 0.0, p95 = 0.0;
    double startMedian = 0.0; // the inverse start solved again after the stroke (the renderer's next upload does it)
    std::size_t moved = 0;
    int samples = 0;
};

// Samples the two engines alternately, so that both see the same load on a shared machine.
std::vector<Stats> measureGrab(const std::vector<DeformationEngine *> &engines, double dragMm, bool quick)
{
    const glm::dvec3 drag = dragMm * glm::dvec3(0.8, 0.6, 0.0); // a drag in the view plane, two components
    std::vector<std::vector<double>> ms(engines.size()), startMs(engines.size());
    std::vector<Stats> stats(engines.size());
    QElapsedTimer budget;
    budget.start();
    const int minSamples = quick ? 3 : 7, maxSamples = quick ? 10 : 41;
    const qint64 budgetMs = quick ? 600 : 4000;
    for (int i = -1; i < maxSamples; ++i) { // i = -1 warms the caches and scratch buffers
        for (std::size_t e = 0; e < engines.size(); ++e) {
            DeformationEngine &engine = *engines[e];
            const glm::dvec3 centre = 0.5 * engine.volumeGeometry().boxSizeMm();
            (void)engine.field().inverseStart(); // current before the stroke, untimed
            QElapsedTimer t;
            t.start();
            const DeformationDelta d = engine.grab(centre, 15.0, drag);
            const double elapsed = double(t.nsecsElapsed()) * 1e-6;
            t.start();
            (void)engine.field().inverseStart();
            const double start = double(t.nsecsElapsed()) * 1e-6;
            engine.revert(d); // back to the undeformed grid, untimed: every sample is the same first step
            stats[e].moved = d.nodes.size();
            if (i >= 0) {
                ms[e].push_back(elapsed);
                startMs[e].push_back(start);
            }
        }
        if (int(ms[0].size()) >= minSamples && budget.elapsed() > budgetMs)
            break;
    }
    for (std::size_t e = 0; e < engines.size(); ++e) {
        std::vector<double> &v = ms[e];
        std::sort(v.begin(), v.end());
        stats[e].samples = int(v.size());
        stats[e].median = v[v.size() / 2];
        stats[e].p95 = v[std::min(v.size() - 1, std::size_t(std::ceil(0.95 * double(v.size())) - 1))];
        std::vector<double> &sv = startMs[e];
        std::sort(sv.begin(), sv.end());
        stats[e].startMedian = sv[sv.size() / 2];
    }
    return stats;
}

// The export's inverse field (what File > Export writes for ITK / 3D Slicer) for the render benchmark's deformation,
// on the volume's own grid: its time, and its worst |phi(y + d(y)) - y| over every 7th sample.
void measureExport(const VolumeGeometry &g, const DisplacementField &field, QJsonObject &out)
{
    const glm::ivec3 dims = InverseDisplacement::defaultDims(g);
    (void)field.inverseStart(); // as in the app, where the renderer has it current
    QElapsedTimer t;
    t.start();
    const InverseDisplacement inv = InverseDisplacement::compute(field, g, dims);
    const double ms = double(t.nsecsElapsed()) * 1e-6;
    double worst = 0.0;
    for (std::size_t i = 0; i < inv.d.size(); i += 7) {
        const std::int64_t x = std::int64_t(i) % dims.x, y = (std::int64_t(i) / dims.x) % dims.y,
                           z = std::int64_t(i) / (std::int64_t(dims.x) * dims.y);
        const glm::dvec3 p = (glm::dvec3(double(x), double(y), double(z)) + 0.5) * inv.spacing;
        const glm::dvec3 X = p + DeformationGrid::boxVectorFromLps(g, glm::dvec3(inv.d[i]));
        worst = std::max(worst, glm::length(field.forward(X) - p));
    }
    std::printf(
        "inverse export %dx%dx%d: %.0f ms, worst |phi(y + d(y)) - y| %.2e mm\n", dims.x, dims.y, dims.z, ms, worst);
    out = QJsonObject { { QStringLiteral("dims"), QStringLiteral("%1x%2x%3").arg(dims.x).arg(dims.y).arg(dims.z) },
        { QStringLiteral("ms"), ms }, { QStringLiteral("worst_residual_mm"), worst } };
}

// PSNR over RGB, in dB (+inf when identical).
double imagePsnr(const QImage &a, const QImage &b)
{
    double sum = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            for (int d : { qRed(p) - qRed(q), qGreen(p) - qGreen(q), qBlue(p) - qBlue(q) })
                sum += double(d) * double(d);
        }
    const double mse = sum / (3.0 * double(a.width()) * double(a.height()));
    return mse > 0.0 ? 10.0 * std::log10(255.0 * 255.0 / mse) : std::numeric_limits<double>::infinity();
}

// Render ms/frame with the deformation off and on, frames interleaved off/on at each camera of the protocol's
// path, so the ratio sees one machine load.
// The volume: --raw (a protocol file), else the 64^3 soft ball above. The deformation: bench::userGrabs.
bool measureRender(const QString &raw, int grabs, int frames, int iterations, bool split, bool quick, QJsonArray &rows,
    QJsonObject &exportRow)
{
    QString error;
    const VolumePtr volume = raw.isEmpty() ? phantom(64) : bench::readProtocolRaw(raw, &error);
    if (!volume) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return false;
    }
    OffscreenRenderer off;
    if (!off.create(QSize(512, 512), &error)) {
        std::fprintf(stderr, "render: %s\n", qPrintable(error));
        return false;
    }
    off.renderer().setVolume(volume);
    off.renderer().setDeformSplit(split);
    off.renderer().setTransferFunction(bench::protocolTf(volume->minValue(), volume->maxValue()));
    // The resampled deformation (RenderSettings::resampleSettledDeformation) in a renderer of its own, whose
    // textures keep the resampling between its frames as the view's do.
    OffscreenRenderer resampledOff;
    if (!resampledOff.create(QSize(512, 512), &error)) {
        std::fprintf(stderr, "render: %s\n", qPrintable(error));
        return false;
    }
    resampledOff.renderer().setVolume(volume);
    resampledOff.renderer().setTransferFunction(off.renderer().transferFunction());
    QString what;
    const DisplacementField field = bench::userGrabs(volume->geometry(), grabs, 20.0, 10.0, &what);
    const QString dims = QStringLiteral("%1x%2x%3").arg(volume->dims().x).arg(volume->dims().y).arg(volume->dims().z);
    const QString vol = raw.isEmpty() ? dims + QStringLiteral(" soft ball") : QFileInfo(raw).fileName();
    std::printf("\nrender, %s, 512x512, composite, k = %d, %s: deformation = %s, max |u| %.2f mm\n", qPrintable(vol),
        iterations, split ? "split at the deformed region's faces" : "one pass", qPrintable(what),
        double(field.maxMagnitude()));
    glm::dvec3 outLo, outHi;
    outwardExtentMm(field, outLo, outHi);
    std::printf("tissue carried out of the box (mm, low/high faces): %.2f %.2f %.2f / %.2f %.2f %.2f\n", outLo.x,
        outLo.y, outLo.z, outHi.x, outHi.y, outHi.z);
    measureExport(volume->geometry(), field, exportRow);
    const DeformedCells cells = deformedCells(field);
    for (bool shade : { false, true }) {
        const CellMarks &m = cells.marks(shade);
        std::printf(
            "deformed cells (shading %s) %.1f%%, their bounds (texture space) %.3f %.3f %.3f - %.3f %.3f %.3f\n",
            shade ? "on" : "off", 100.0 * m.markedFraction(), double(std::max(m.boxMin.x, 0.0f)),
            double(std::max(m.boxMin.y, 0.0f)), double(std::max(m.boxMin.z, 0.0f)), double(std::min(m.boxMax.x, 1.0f)),
            double(std::min(m.boxMax.y, 1.0f)), double(std::min(m.boxMax.z, 1.0f)));
    }
    std::printf("%-8s %-10s %10s %10s %10s %10s\n", "shade", "deform", "median_ms", "ratio", "cells_%", "empty_%");
    bench::TimingOptions timing;
    timing.frames = frames;
    if (quick) {
        timing.frames = 3;
        timing.warmup = 1;
        timing.repeats = 1;
    }
    for (bool shade : { false, true }) {
        RenderSettings s;
        s.shading = shade;
        s.inverseIterations = iterations;
        RenderSettings resampled = s;
        resampled.resampleSettledDeformation = true;
        // Once before the timing: the resampling itself (the first frame after a release pays it).
        resampledOff.renderer().setDisplacementField(&field);
        resampledOff.draw(bench::protocolCamera(*volume), resampled, &error);
        const double resampleMs = resampledOff.renderer().lastResampleMs();
        const std::vector<bench::FrameTiming> t = bench::timeFramesInterleaved(
            off, *volume, { { s, nullptr }, { s, &field }, { resampled, &field, &resampledOff } }, timing);
        const double cells = 100.0 * off.renderer().deformedCellFraction(shade);
        const VoxelBox box = resampledOff.renderer().resampledBox();
        std::printf(
            "resampled region %d x %d x %d voxels, resampled in %.1f ms (with its upload), drawn resampled: %s\n",
            box.dims().x, box.dims().y, box.dims().z, resampleMs,
            resampledOff.renderer().lastFrameResampled() ? "yes" : "no");
        // How far the resampled frame is from the inverse-per-sample frame, on the path's last camera.
        Camera last = bench::protocolCamera(*volume);
        off.renderer().setDisplacementField(&field);
        off.draw(last, s, &error);
        const QImage inverseImage = off.image();
        resampledOff.draw(last, resampled, &error);
        const double agreement = imagePsnr(inverseImage, resampledOff.image());
        std::printf("resampled against inverse frame: PSNR %.1f dB\n", agreement);
        const char *names[3] = { "off", "inverse", "resampled" };
        for (int deform = 0; deform < 3; ++deform) {
            const bench::FrameTiming &ft = t[std::size_t(deform)];
            const double ratio = ft.medianMs / t[0].medianMs;
            std::printf("%-8s %-10s %10.1f %10.3f %10.1f %10.1f\n", shade ? "on" : "off", names[deform], ft.medianMs,
                ratio, deform ? cells : 0.0, 100.0 * ft.emptyBricks);
            std::fflush(stdout);
            QJsonArray blocks;
            for (double b : ft.blockMedians)
                blocks.append(b);
            rows.append(QJsonObject { { QStringLiteral("deform"), names[deform] },
                { QStringLiteral("shade"), shade ? "on" : "off" }, { QStringLiteral("volume"), vol },
                { QStringLiteral("deformation"), deform ? what : QString() },
                { QStringLiteral("inverse_iterations"), iterations }, { QStringLiteral("split"), split },
                { QStringLiteral("median_ms"), ft.medianMs }, { QStringLiteral("block_medians_ms"), blocks },
                { QStringLiteral("ratio_to_off"), ratio },
                { QStringLiteral("deformed_cells"), deform ? cells / 100.0 : 0.0 },
                { QStringLiteral("resample_ms"), deform == 2 ? resampleMs : 0.0 },
                { QStringLiteral("psnr_to_inverse_db"), deform == 2 ? agreement : 0.0 },
                { QStringLiteral("empty_bricks"), ft.emptyBricks } });
        }
    }
    return true;
}

int runDeform(const QStringList &args)
{
    QString outdir;
    QString raw;
    int grabs = 1;
    int frames = 15;
    int iterations = RenderSettings().inverseIterations;
    bool quick = false;
    bool split = true;
    bool render = true;
    bool grab = true;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--outdir") && i + 1 < args.size())
            outdir = args[++i];
        else if (args[i] == QLatin1String("--raw") && i + 1 < args.size())
            raw = args[++i];
        else if (args[i] == QLatin1String("--grabs") && i + 1 < args.size())
            grabs = args[++i].toInt();
        else if (args[i] == QLatin1String("--frames") && i + 1 < args.size())
            frames = std::max(1, args[++i].toInt());
        else if (args[i] == QLatin1String("--iterations") && i + 1 < args.size())
            iterations = std::clamp(args[++i].toInt(), 1, 16);
        else if (args[i] == QLatin1String("--no-split"))
            split = false;
        else if (args[i] == QLatin1String("--quick"))
            quick = true;
        else if (args[i] == QLatin1String("--no-render"))
            render = false;
        else if (args[i] == QLatin1String("--no-grab"))
            grab = false;
        else {
            std::fprintf(stderr,
                "usage: palpate-bench deform [--outdir DIR] [--quick] [--raw name_WxHxD_type.raw] [--grabs 1] "
                "[--frames 15] [--iterations 3] [--no-split] [--no-render] [--no-grab]\n");
            return 2;
        }
    }
    TransferFunction tf;
    tf.setStiffnessCurve({ { 0.0, 0.0 }, { 255.0, 0.0 } });
    QJsonArray rows;
    std::printf("%-12s %-12s %8s %10s %10s %10s %8s %12s %10s\n", "grid", "volume", "drag_mm", "median_ms", "p95_ms",
        "moved", "samples", "stiffness_ms", "start_ms");
    const int volumeSizes[2] = { 64, 512 };
    VolumePtr volumes[2];
    for (int v = 0; v < 2; ++v)
        if (!(volumes[v] = phantom(volumeSizes[v])))
            return 1;
    for (int g : grab ? std::vector<int> { 16, 32, 64, 128 } : std::vector<int> {}) {
        std::vector<std::unique_ptr<DeformationEngine>> engines;
        double stiffMs[2];
        for (int v = 0; v < 2; ++v) {
            engines.push_back(std::make_unique<DeformationEngine>(volumes[v]->geometry(), g));
            QElapsedTimer t;
            t.start();
            engines.back()->setMaterialSource(volumes[v], tf); // scanned and classified here, once per grid
            stiffMs[v] = double(t.nsecsElapsed()) * 1e-6;
        }
        for (double drag : { 10.0, 30.0 }) {
            const std::vector<Stats> st = measureGrab({ engines[0].get(), engines[1].get() }, drag, quick);
            for (int v = 0; v < 2; ++v) {
                const Stats &s = st[std::size_t(v)];
                const glm::ivec3 n = engines[std::size_t(v)]->nodes();
                const QString grid = QStringLiteral("%1x%2x%3").arg(n.x).arg(n.y).arg(n.z);
                const QString vol = QStringLiteral("%1x%1x%1").arg(volumeSizes[v]);
                std::printf("%-12s %-12s %8.0f %10.3f %10.3f %10zu %8d %12.1f %10.3f\n", qPrintable(grid),
                    qPrintable(vol), drag, s.median, s.p95, s.moved, s.samples, stiffMs[v], s.startMedian);
                std::fflush(stdout);
                rows.append(QJsonObject { { QStringLiteral("grid"), grid }, { QStringLiteral("volume"), vol },
                    { QStringLiteral("drag_mm"), drag }, { QStringLiteral("median_ms"), s.median },
                    { QStringLiteral("p95_ms"), s.p95 },
                    { QStringLiteral("inverse_start_median_ms"), s.startMedian } });
            }
        }
    }
    QJsonArray renderRows;
    QJsonObject exportRow;
    if (render && !measureRender(raw, grabs, frames, iterations, split, quick, renderRows, exportRow))
        return 1;
    if (!outdir.isEmpty()) {
        QDir().mkpath(outdir);
        QFile f(QDir(outdir).filePath(QStringLiteral("deform.json")));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(f.fileName()));
            return 1;
        }
        f.write(QJsonDocument(QJsonObject { { QStringLiteral("grab"), rows }, { QStringLiteral("render"), renderRows },
                                  { QStringLiteral("export"), exportRow } })
                    .toJson());
        std::printf("wrote %s\n", qPrintable(f.fileName()));
    }
    return 0;
}

const bool registered = palpate::bench::registerCommand(QStringLiteral("deform"),
    QStringLiteral("ChainMail grab step: grids 16-128, 64^3/512^3 volumes, 10/30 mm"), runDeform);

} // namespace
