// SPDX-License-Identifier: MIT
// palpate-bench deform: the time of one ChainMail grab step against grid size, volume size and drag length.
//   palpate-bench deform [--outdir DIR] [--quick]
// Both volumes span the same 256 mm box (64^3 at 4 mm, 512^3 at 0.5 mm), so any difference between them would
// be a cost of the volume's size: the node stiffness is sampled from the volume once per grid, never per grab.
#include "benchregistry.h"

#include "core/deform/deformationengine.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cstdio>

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
    std::size_t moved = 0;
    int samples = 0;
};

Stats measureGrab(DeformationEngine &engine, double dragMm, bool quick)
{
    const glm::dvec3 centre = 0.5 * engine.volumeGeometry().boxSizeMm();
    const glm::dvec3 drag = dragMm * glm::dvec3(0.8, 0.6, 0.0); // a drag in the view plane, two components
    std::vector<double> ms;
    QElapsedTimer budget;
    budget.start();
    Stats s;
    const int minSamples = quick ? 3 : 7, maxSamples = quick ? 10 : 41;
    const qint64 budgetMs = quick ? 300 : 2000;
    for (int i = -1; i < maxSamples; ++i) { // i = -1 warms the caches and scratch buffers
        QElapsedTimer t;
        t.start();
        const DeformationDelta d = engine.grab(centre, 15.0, drag);
        const double elapsed = double(t.nsecsElapsed()) * 1e-6;
        engine.revert(d); // back to the undeformed grid, untimed: every sample is the same first step
        s.moved = d.nodes.size();
        if (i < 0)
            continue;
        ms.push_back(elapsed);
        if (int(ms.size()) >= minSamples && budget.elapsed() > budgetMs)
            break;
    }
    std::sort(ms.begin(), ms.end());
    s.samples = int(ms.size());
    s.median = ms[ms.size() / 2];
    s.p95 = ms[std::min(ms.size() - 1, std::size_t(std::ceil(0.95 * double(ms.size())) - 1))];
    return s;
}

int runDeform(const QStringList &args)
{
    QString outdir;
    bool quick = false;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--outdir") && i + 1 < args.size())
            outdir = args[++i];
        else if (args[i] == QLatin1String("--quick"))
            quick = true;
        else {
            std::fprintf(stderr, "usage: palpate-bench deform [--outdir DIR] [--quick]\n");
            return 2;
        }
    }
    TransferFunction tf;
    tf.setStiffnessCurve({{0.0, 0.0}, {255.0, 0.0}});
    QJsonArray rows;
    std::printf("%-12s %-12s %8s %10s %10s %10s %8s %12s\n", "grid", "volume", "drag_mm", "median_ms", "p95_ms", "moved", "samples",
                "stiffness_ms");
    for (int vn : {64, 512}) {
        const VolumePtr volume = phantom(vn);
        if (!volume)
            return 1;
        for (int g : {16, 32, 64, 128}) {
            DeformationEngine engine(volume->geometry(), g);
            QElapsedTimer t;
            t.start();
            engine.setStiffnessSource(volume, tf); // sampled here, once per grid
            const double stiffMs = double(t.nsecsElapsed()) * 1e-6;
            for (double drag : {10.0, 30.0}) {
                const Stats s = measureGrab(engine, drag, quick);
                const glm::ivec3 n = engine.nodes();
                const QString grid = QStringLiteral("%1x%2x%3").arg(n.x).arg(n.y).arg(n.z);
                const QString vol = QStringLiteral("%1x%1x%1").arg(vn);
                std::printf("%-12s %-12s %8.0f %10.3f %10.3f %10zu %8d %12.1f\n", qPrintable(grid), qPrintable(vol), drag, s.median, s.p95,
                            s.moved, s.samples, stiffMs);
                std::fflush(stdout);
                rows.append(QJsonObject{{QStringLiteral("grid"), grid},
                                        {QStringLiteral("volume"), vol},
                                        {QStringLiteral("drag_mm"), drag},
                                        {QStringLiteral("median_ms"), s.median},
                                        {QStringLiteral("p95_ms"), s.p95}});
            }
        }
    }
    if (!outdir.isEmpty()) {
        QDir().mkpath(outdir);
        QFile f(QDir(outdir).filePath(QStringLiteral("deform.json")));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(f.fileName()));
            return 1;
        }
        f.write(QJsonDocument(QJsonObject{{QStringLiteral("grab"), rows}, {QStringLiteral("render"), QJsonArray()}}).toJson());
        std::printf("wrote %s\n", qPrintable(f.fileName()));
    }
    return 0;
}

const bool registered = palpate::bench::registerCommand(QStringLiteral("deform"),
                                                        QStringLiteral("ChainMail grab step: grids 16-128, 64^3/512^3 volumes, 10/30 mm"),
                                                        runDeform);

} // namespace
