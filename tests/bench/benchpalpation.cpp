// SPDX-License-Identifier: MIT
// palpate-bench palpation: what the probe does to tissue with the defaults a user gets on opening a volume
// (the TF the volume opens with, the 32-node grid, the default limits and influence distance), on the built-in
// phantom and on the mricron ch2 MRI. Per subject: a grab of 10 and of 20 mm (radius 20) at a surface point,
// |u| at the grabbed point / D and |u| of tissue nodes in shells around it; a push in air next to the surface;
// a push whose sphere (radius 15) reaches 10 mm into the surface: the dent and |u| beyond 60 mm; the inverse's
// worst residual |phi(phi^-1(y)) - y| over random points of the deformed region per iteration count; step
// times at 32^3 and 64^3.
//   palpate-bench palpation [--outdir DIR] [--grid N (default 48)] [--phantom-only]
#include "benchregistry.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/strokeplayer.h"
#include "core/io/volumeloader.h"
#include "core/tf/initialtransferfunction.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>

namespace {

using namespace palpate;

struct Subject
{
    QString name;
    VolumePtr volume;
    TransferFunction tf;
    glm::dvec3 surface { 0.0 }; // LPS, first visible tissue on the ray through the centre (findSurface)
    glm::dvec3 inward { 0.0 }; // LPS, the ray's direction
    glm::dvec3 tangent { 0.0 }; // LPS, the grab's drag direction, across the ray
    double marginMm = 0.0; // air between the box face and the surface along the ray
};

std::unique_ptr<DeformationEngine> freshEngine(const Subject &s, int grid)
{
    auto e = std::make_unique<DeformationEngine>(s.volume->geometry(), grid);
    e->setMaterialSource(s.volume, s.tf);
    return e;
}

// The first point along the ray from outside the box, right to left through the centre, whose value the TF shows
// (the probe picks the first visible point under the cursor likewise). From the side: the phantom's head reaches to
// within 10 mm of the box at the front, where the pinned box faces would hold any stroke.
bool findSurface(Subject &s, const DeformationEngine &e)
{
    // Of the six rays along the patient axes through the centre, the one with the most air before the tissue:
    // a template cropped to the head (ch2) or a phantom that fills its box at the front leaves little room at
    // some faces. The drag runs across the ray (superior, or anterior for a vertical ray).
    const VolumeGeometry &g = s.volume->geometry();
    const glm::dvec3 centre = DeformationGrid::lpsFromBoxMm(g, 0.5 * g.boxSizeMm());
    const double half = 0.5 * glm::length(g.boxSizeMm());
    double bestMargin = -1.0;
    for (int axis = 0; axis < 3; ++axis)
        for (int sign = -1; sign <= 1; sign += 2) {
            glm::dvec3 dir(0.0);
            dir[axis] = double(sign);
            double enteredAt = 0.0;
            bool entered = false;
            for (double t = -half; t < half; t += 0.25) {
                const glm::dvec3 p = centre + t * dir;
                const glm::dvec3 b = DeformationGrid::boxMmFromLps(g, p);
                const bool inside = glm::all(glm::greaterThanEqual(b, glm::dvec3(0.0)))
                    && glm::all(glm::lessThanEqual(b, g.boxSizeMm()));
                if (!inside)
                    continue;
                if (!entered) {
                    entered = true;
                    enteredAt = t;
                }
                if (e.isTissueAt(b)) {
                    if (t - enteredAt > bestMargin) {
                        bestMargin = t - enteredAt;
                        s.surface = p;
                        s.inward = dir;
                        s.tangent = axis == 2 ? glm::dvec3(0.0, -1.0, 0.0) : glm::dvec3(0.0, 0.0, 1.0);
                    }
                    break;
                }
            }
        }
    s.marginMm = bestMargin;
    return bestMargin >= 0.0;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::nth_element(v.begin(), v.begin() + std::ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
}

// |u| of tissue nodes binned by rest distance from `centre` (box mm).
QJsonArray shells(const DeformationEngine &e, const glm::dvec3 &centre, const std::vector<double> &edges)
{
    std::vector<std::vector<double>> bins(edges.size());
    const DisplacementField &f = e.field();
    const glm::ivec3 n = f.nodes();
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const std::int64_t i = f.nodeIndex(a, b, c);
                if (e.nodeClass(i) == TissueClass::Void)
                    continue;
                const double d = glm::length(f.nodeRestPosition(a, b, c) - centre);
                for (std::size_t k = edges.size(); k-- > 0;)
                    if (d >= edges[k]) {
                        bins[k].push_back(glm::length(f.at(i)));
                        break;
                    }
            }
    QJsonArray out;
    for (std::size_t k = 0; k < edges.size(); ++k) {
        const double mx = bins[k].empty() ? 0.0 : *std::max_element(bins[k].begin(), bins[k].end());
        out.append(QJsonObject { { QStringLiteral("from_mm"), edges[k] },
            { QStringLiteral("to_mm"),
                k + 1 < edges.size() ? QJsonValue(edges[k + 1]) : QJsonValue(QStringLiteral("inf")) },
            { QStringLiteral("nodes"), int(bins[k].size()) }, { QStringLiteral("median_mm"), median(bins[k]) },
            { QStringLiteral("max_mm"), mx } });
    }
    return out;
}

double maxTissueBeyond(const DeformationEngine &e, const glm::dvec3 &centre, double distance)
{
    double worst = 0.0;
    const DisplacementField &f = e.field();
    const glm::ivec3 n = f.nodes();
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const std::int64_t i = f.nodeIndex(a, b, c);
                if (e.nodeClass(i) != TissueClass::Void && glm::length(f.nodeRestPosition(a, b, c) - centre) > distance)
                    worst = std::max(worst, double(glm::length(f.at(i))));
            }
    return worst;
}

// Worst and 99th-percentile |phi(phi^-1_k(y)) - y| in voxels over random y where the field moves.
QJsonArray inverseResiduals(const DeformationEngine &e, const std::vector<int> &iterations)
{
    const DisplacementField &f = e.field();
    const glm::ivec3 n = f.nodes();
    glm::dvec3 lo(1e30), hi(-1e30);
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a)
                if (glm::length(f.at(f.nodeIndex(a, b, c))) > 1e-3f) {
                    const glm::dvec3 p = f.nodeRestPosition(a, b, c) + glm::dvec3(f.at(f.nodeIndex(a, b, c)));
                    lo = glm::min(lo, p);
                    hi = glm::max(hi, p);
                }
    QJsonArray out;
    if (hi.x < lo.x)
        return out;
    const double voxel = e.volumeGeometry().minSpacing();
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> ux(lo.x, hi.x), uy(lo.y, hi.y), uz(lo.z, hi.z);
    std::vector<glm::dvec3> ys;
    while (ys.size() < 20000) {
        const glm::dvec3 y(ux(rng), uy(rng), uz(rng));
        if (glm::length(f.sample(y)) > 1e-3)
            ys.push_back(y);
        if (ys.size() == 0 && ux(rng) > 1e30)
            break;
    }
    for (int k : iterations) {
        std::vector<double> r;
        r.reserve(ys.size());
        for (const glm::dvec3 &y : ys)
            r.push_back(glm::length(f.forward(f.inverse(y, k)) - y) / voxel);
        std::sort(r.begin(), r.end());
        out.append(QJsonObject { { QStringLiteral("iterations"), k }, { QStringLiteral("worst_voxel"), r.back() },
            { QStringLiteral("p99_voxel"), r[r.size() * 99 / 100] } });
    }
    return out;
}

QJsonObject measureGrab(const Subject &s, int grid, double dragMm)
{
    auto e = freshEngine(s, grid);
    const VolumeGeometry &g = s.volume->geometry();
    const double r = 20.0;
    const glm::dvec3 at = DeformationGrid::boxMmFromLps(g, s.surface);
    StrokePlayer::play(*e, { ScriptedStroke::Tool::Grab, s.surface, dragMm * s.tangent, r, -1.0 });
    const double moved = glm::length(e->field().sample(at));
    QJsonObject o { { QStringLiteral("drag_mm"), dragMm }, { QStringLiteral("radius_mm"), r },
        { QStringLiteral("grabbed_point_ratio"), moved / dragMm },
        { QStringLiteral("shells"), shells(*e, at, { r, 2 * r, 3 * r, 4 * r }) },
        { QStringLiteral("inverse"), inverseResiduals(*e, { 2, 3, 4, 5, 6 }) } };
    std::printf("%-10s grab %4.0f mm: grabbed point %.2f D; shells (median/max mm)", qPrintable(s.name), dragMm,
        moved / dragMm);
    for (const QJsonValue &sh : o.value(QStringLiteral("shells")).toArray())
        std::printf("  %.0f+: %.2f/%.2f", sh[QStringLiteral("from_mm")].toDouble(),
            sh[QStringLiteral("median_mm")].toDouble(), sh[QStringLiteral("max_mm")].toDouble());
    std::printf("\n");
    return o;
}

QJsonObject measurePush(const Subject &s, int grid)
{
    const VolumeGeometry &g = s.volume->geometry();
    const double r = 15.0;
    QJsonObject o;
    {
        auto e = freshEngine(s, grid);
        // In air: the sphere 5 mm in front of the surface, swept sideways by 20 mm.
        const glm::dvec3 c = s.surface - (r + 5.0) * s.inward;
        StrokePlayer::play(*e, { ScriptedStroke::Tool::Push, c, c + 20.0 * s.tangent, r, -1.0 });
        o.insert(QStringLiteral("air_max_tissue_mm"), maxTissueBeyond(*e, glm::dvec3(0.0), -1.0));
    }
    auto e = freshEngine(s, grid);
    // Touching at the surface point, then driven in by 10 mm along the ray, as a drag or the wheel does.
    const glm::dvec3 c0 = s.surface - r * s.inward;
    StrokePlayer::play(*e, { ScriptedStroke::Tool::Push, c0, c0 + 10.0 * s.inward, r, -1.0 });
    const glm::dvec3 contact = DeformationGrid::boxMmFromLps(g, s.surface);
    const glm::dvec3 inwardBox = DeformationGrid::boxVectorFromLps(g, s.inward);
    const double dent = glm::dot(e->field().sample(contact), inwardBox);
    o.insert(QStringLiteral("radius_mm"), r);
    o.insert(QStringLiteral("depth_mm"), 10.0);
    o.insert(QStringLiteral("dent_mm"), dent);
    o.insert(QStringLiteral("beyond_60mm_max_mm"), maxTissueBeyond(*e, contact, 60.0));
    o.insert(QStringLiteral("inverse"), inverseResiduals(*e, { 2, 3, 4, 5, 6 }));
    std::printf("%-10s push: in air max tissue %.3f mm; 10 mm in: dent %.2f mm, beyond 60 mm max %.3f mm\n",
        qPrintable(s.name), o.value(QStringLiteral("air_max_tissue_mm")).toDouble(), dent,
        o.value(QStringLiteral("beyond_60mm_max_mm")).toDouble());
    for (const QJsonValue &v : o.value(QStringLiteral("inverse")).toArray())
        std::printf("%-10s   inverse k=%2d: worst %.4f voxel, p99 %.4f\n", qPrintable(s.name),
            v[QStringLiteral("iterations")].toInt(), v[QStringLiteral("worst_voxel")].toDouble(),
            v[QStringLiteral("p99_voxel")].toDouble());
    return o;
}

QJsonObject stepTimes(const Subject &s)
{
    QJsonObject o;
    // A drag the tissue follows (to 20 mm, radius 20) and one far past what it can follow (to 120 mm, radius 25.5,
    // as palpate-bench interact drags): there every probe node stops at its links' limit over the whole influence
    // sphere.
    struct Drag
    {
        const char *key;
        double toMm, radiusMm;
    };
    for (const Drag &d :
        { Drag { "grab_step_median_ms_%1", 20.0, 20.0 }, Drag { "saturated_grab_step_median_ms_%1", 120.0, 25.5 } })
        for (int grid : { 32, 48, 64 }) {
            auto e = freshEngine(s, grid);
            const VolumeGeometry &g = s.volume->geometry();
            const glm::dvec3 at = DeformationGrid::boxMmFromLps(g, s.surface);
            std::vector<double> ms;
            DeformationDelta last;
            // As the grab tool drags: revert the previous step, grab the total drag so far.
            for (int i = 1; i <= 25; ++i) {
                QElapsedTimer t;
                t.start();
                if (!last.isEmpty() || last.hasStroke)
                    e->revert(last);
                last = e->grab(at, d.radiusMm, DeformationGrid::boxVectorFromLps(g, d.toMm * i / 25.0 * s.tangent));
                ms.push_back(double(t.nsecsElapsed()) * 1e-6);
            }
            o.insert(QString::fromLatin1(d.key).arg(grid), median(ms));
            std::printf("%-10s grab step, drag to %3.0f mm (radius %.1f), %d^3: median %.3f ms\n", qPrintable(s.name),
                d.toMm, d.radiusMm, grid, median(ms));
        }
    return o;
}

int runPalpation(const QStringList &args)
{
    QString outdir;
    int grid = DeformationGrid::defaultNodes;
    bool phantomOnly = false;
    for (int i = 0; i < args.size(); ++i) {
        if (args[i] == QLatin1String("--outdir") && i + 1 < args.size())
            outdir = args[++i];
        else if (args[i] == QLatin1String("--grid") && i + 1 < args.size())
            grid = args[++i].toInt();
        else if (args[i] == QLatin1String("--phantom-only"))
            phantomOnly = true;
        else {
            std::fprintf(
                stderr, "usage: palpate-bench palpation [--outdir DIR] [--grid N (default 48)] [--phantom-only]\n");
            return 2;
        }
    }
    QStringList sources { QStringLiteral("phantom:shepp-logan") };
    const QString ch2 = QStringLiteral("/usr/share/mricron/templates/ch2.nii.gz");
    if (!phantomOnly) {
        if (!QFileInfo::exists(ch2)) {
            std::fprintf(stderr, "%s is missing (Debian package mricron-data)\n", qPrintable(ch2));
            return 1;
        }
        sources << ch2;
    }
    QJsonArray subjects;
    for (const QString &src : sources) {
        const LoadResult lr = loadVolume(src);
        if (!lr.ok()) {
            std::fprintf(stderr, "%s\n", qPrintable(lr.message()));
            return 1;
        }
        Subject s { src.startsWith(QLatin1String("phantom")) ? QStringLiteral("phantom") : QStringLiteral("ch2"),
            lr.volume, initialTransferFunction(*lr.volume) };
        if (!findSurface(s, *freshEngine(s, grid))) {
            std::fprintf(stderr, "%s: no visible tissue on the anterior ray\n", qPrintable(src));
            return 1;
        }
        std::printf("%-10s surface at LPS (%.1f, %.1f, %.1f), ray (%.0f, %.0f, %.0f), %.1f mm of air before it\n",
            qPrintable(s.name), s.surface.x, s.surface.y, s.surface.z, s.inward.x, s.inward.y, s.inward.z, s.marginMm);
        QJsonObject so { { QStringLiteral("subject"), s.name }, { QStringLiteral("source"), src },
            { QStringLiteral("grid"), grid },
            { QStringLiteral("surface_lps"), QJsonArray { s.surface.x, s.surface.y, s.surface.z } },
            { QStringLiteral("ray_lps"), QJsonArray { s.inward.x, s.inward.y, s.inward.z } },
            { QStringLiteral("air_before_surface_mm"), s.marginMm } };
        so.insert(QStringLiteral("grab"), QJsonArray { measureGrab(s, grid, 10.0), measureGrab(s, grid, 20.0) });
        so.insert(QStringLiteral("push"), measurePush(s, grid));
        so.insert(QStringLiteral("steps"), stepTimes(s));
        subjects.append(so);
    }
    if (!outdir.isEmpty()) {
        QDir().mkpath(outdir);
        QFile f(QDir(outdir).filePath(QStringLiteral("palpation.json")));
        if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate)) {
            std::fprintf(stderr, "cannot write %s\n", qPrintable(f.fileName()));
            return 1;
        }
        f.write(QJsonDocument(QJsonObject { { QStringLiteral("subjects"), subjects } }).toJson());
        std::printf("wrote %s\n", qPrintable(f.fileName()));
    }
    return 0;
}

const bool registered = palpate::bench::registerCommand(QStringLiteral("palpation"),
    QStringLiteral("what the probe does to tissue: locality, air, dent, inverse, step times"), runPalpation);

} // namespace
