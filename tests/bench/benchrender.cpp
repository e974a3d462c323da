// SPDX-License-Identifier: MIT
// palpate-bench render: the GL ray caster under ../shared/bench/PROTOCOL.md, so its figures stand beside
// vtk_peer.py's (VTK 9.1's GPU ray caster) from one run on one machine.
#include "benchregistry.h"

#include "core/deform/displacementfield.h"
#include "core/raycast/camera.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"
#include "render/offscreenrenderer.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QOpenGLContext>
#include <QOpenGLFunctions>
#include <QRegularExpression>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace palpate::bench {
namespace {

struct Options
{
    QString raw;
    QStringList shading{QStringLiteral("off"), QStringLiteral("on")};
    QStringList blend{QStringLiteral("composite"), QStringLiteral("mip")};
    QStringList skipping{QStringLiteral("on"), QStringLiteral("off")};
    QStringList deform{QStringLiteral("off")}; // "on": a smooth 10 mm bulge on a 32^3 grid, k = 3
    int frames = 15;
    int minFrames = 5;
    int warmup = 3;
    int repeats = 2;
    double maxSeconds = 20.0;
    double sampleDistance = 0.5;
    double unitDistance = 1.0;
    double azimuthStep = 2.0;
    int size = 512;
    QString outdir;
};

VolumePtr readRaw(const QString &path, QString *error)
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
    if (!f.open(QIODevice::ReadOnly) || f.size() != v->byteSize() || f.read(static_cast<char *>(v->data()), v->byteSize()) != v->byteSize()) {
        *error = QStringLiteral("%1: cannot read %2 bytes").arg(path).arg(v->byteSize());
        return nullptr;
    }
    v->markModified();
    return v;
}

TransferFunction protocolTf(double lo, double hi)
{
    // PROTOCOL.md: opacity (0,0) (0.2,0) (0.8,0.6) (1,0.6); colour at 0, 0.2, 0.5, 0.8, 1, linear in between.
    struct P { double s; glm::vec3 c; };
    const P colours[] = {{0.0, {0, 0, 0}}, {0.2, {0.55f, 0.25f, 0.15f}}, {0.5, {0.9f, 0.6f, 0.35f}}, {0.8, {1, 0.95f, 0.85f}}, {1.0, {1, 1, 1}}};
    auto opacity = [](double s) { return s <= 0.2 ? 0.0 : (s >= 0.8 ? 0.6 : (s - 0.2) / 0.6 * 0.6); };
    std::vector<TfPoint> pts;
    for (const P &p : colours)
        pts.push_back({lo + p.s * (hi - lo), p.c, opacity(p.s)});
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

// A smooth bulge of up to `amount` mm toward the first camera, so the deformed path does real work.
DisplacementField benchField(const Volume &v, double amount)
{
    DisplacementField f(glm::ivec3(32), v.geometry().boxSizeMm());
    const glm::dvec3 box = f.boxSizeMm();
    const glm::dvec3 centre = 0.5 * box + glm::dvec3(0.25, 0.15, 0.25) * box;
    const double radius = 0.25 * glm::length(box);
    for (int c = 0; c < 32; ++c)
        for (int b = 0; b < 32; ++b)
            for (int a = 0; a < 32; ++a) {
                const double r = glm::length(f.nodeRestPosition(a, b, c) - centre) / radius;
                f.set(f.nodeIndex(a, b, c), glm::vec3(glm::dvec3(0.5, 0.3, 0.8) * (amount * std::exp(-2.0 * r * r))));
            }
    f.touch();
    return f;
}

double median(std::vector<double> v)
{
    if (v.empty())
        return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

bool parse(const QStringList &args, Options &o)
{
    for (int i = 0; i < args.size(); ++i) {
        const QString &a = args[i];
        const QString next = i + 1 < args.size() ? args[i + 1] : QString();
        auto take = [&]() { ++i; return next; };
        if (a == QLatin1String("--raw")) o.raw = take();
        else if (a == QLatin1String("--shading")) o.shading = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--blend")) o.blend = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--skipping")) o.skipping = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--deform")) o.deform = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--frames")) o.frames = take().toInt();
        else if (a == QLatin1String("--min-frames")) o.minFrames = take().toInt();
        else if (a == QLatin1String("--warmup")) o.warmup = take().toInt();
        else if (a == QLatin1String("--repeats")) o.repeats = take().toInt();
        else if (a == QLatin1String("--max-seconds")) o.maxSeconds = take().toDouble();
        else if (a == QLatin1String("--sample-distance")) o.sampleDistance = take().toDouble();
        else if (a == QLatin1String("--unit-distance")) o.unitDistance = take().toDouble();
        else if (a == QLatin1String("--azimuth-step")) o.azimuthStep = take().toDouble();
        else if (a == QLatin1String("--size")) o.size = take().toInt();
        else if (a == QLatin1String("--outdir")) o.outdir = take();
        else {
            std::fprintf(stderr, "unknown option %s\n", qPrintable(a));
            return false;
        }
    }
    return !o.raw.isEmpty() && o.frames > 0 && o.repeats > 0 && o.size > 0;
}

int runRender(const QStringList &args)
{
    Options o;
    if (!parse(args, o)) {
        std::fprintf(stderr, "usage: palpate-bench render --raw name_WxHxD_type.raw [--shading off,on] [--blend composite,mip]\n"
                             "       [--skipping on,off] [--deform off,on] [--frames 15] [--warmup 3] [--repeats 2] [--sample-distance 0.5]\n"
                             "       [--unit-distance 1] [--size 512] [--outdir DIR]\n");
        return 2;
    }
    QString error;
    const VolumePtr volume = readRaw(o.raw, &error);
    if (!volume) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    OffscreenRenderer off;
    if (!off.create(QSize(o.size, o.size), &error)) {
        std::fprintf(stderr, "%s\n", qPrintable(error));
        return 1;
    }
    off.renderer().setVolume(volume);
    off.renderer().setTransferFunction(protocolTf(volume->minValue(), volume->maxValue()));
    const QString glRenderer = QString::fromLatin1(reinterpret_cast<const char *>(QOpenGLContext::currentContext()->functions()->glGetString(GL_RENDERER)));
    const QString dims = QStringLiteral("%1x%2x%3").arg(volume->dims().x).arg(volume->dims().y).arg(volume->dims().z);
    const QString dtype = voxelTypeName(volume->voxelType());
    if (!o.outdir.isEmpty())
        QDir().mkpath(o.outdir);

    QJsonArray summary;
    bool first = true;
    const DisplacementField field = benchField(*volume, 10.0);
    for (const QString &deform : o.deform)
    for (const QString &blend : o.blend)
        for (const QString &shade : o.shading)
            for (const QString &skip : o.skipping) {
                const bool mip = blend == QLatin1String("mip");
                // MIP has neither shading nor TF-aware skipping: run it once.
                if (mip && (shade != o.shading.front() || skip != o.skipping.front()))
                    continue;
                RenderSettings s;
                s.blendMode = mip ? BlendMode::Maximum : BlendMode::Composite;
                s.shading = !mip && shade == QLatin1String("on");
                s.emptySpaceSkipping = skip == QLatin1String("on");
                s.jitter = false;
                s.sampleDistance = o.sampleDistance;
                s.opacityUnitDistance = o.unitDistance;
                const bool deformed = deform == QLatin1String("on");
                off.renderer().setDisplacementField(deformed ? &field : nullptr);
                QString name = QStringLiteral("palpate_%1_%2_%3_shade%4_skip%5").arg(dims, dtype, blend, s.shading ? QStringLiteral("on") : QStringLiteral("off"), skip);
                if (deformed)
                    name += QStringLiteral("_deform");

                Camera cam = protocolCamera(*volume);
                const Camera canonical = cam;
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
                off.draw(cam, s, &error); // first frame: shader compile, uploads (volume only the first time)
                const double firstMs = double(t.nsecsElapsed()) * 1e-6;
                if (first)
                    std::printf("first frame incl. volume upload and brick ranges: %.1f ms\n", firstMs);
                first = false;
                for (int i = 0; i < o.warmup; ++i)
                    frame();
                std::vector<double> all;
                QJsonArray blockMedians;
                std::vector<double> meds;
                for (int r = 0; r < o.repeats; ++r) {
                    std::vector<double> times;
                    QElapsedTimer block;
                    block.start();
                    while (int(times.size()) < o.frames) {
                        times.push_back(frame());
                        if (int(times.size()) >= o.minFrames && block.elapsed() > qint64(o.maxSeconds * 1000.0))
                            break;
                    }
                    meds.push_back(median(times));
                    blockMedians.append(meds.back());
                    all.insert(all.end(), times.begin(), times.end());
                }
                const double med = median(all);
                const auto [mn, mx] = std::minmax_element(all.begin(), all.end());
                std::printf("%-58s median %8.1f ms  (%d frames, blocks %s)  %6.2f fps  first %.0f ms  empty bricks %.0f%%\n", qPrintable(name), med,
                            int(all.size()), qPrintable([&] { QStringList b; for (double m : meds) b << QString::number(m, 'f', 1); return b.join(QLatin1Char('/')); }()),
                            1000.0 / med, firstMs, 100.0 * off.renderer().emptyBrickFraction());
                std::fflush(stdout);
                summary.append(QJsonObject{{"name", name}, {"dims", dims}, {"dtype", dtype}, {"blend", blend},
                                           {"shade", s.shading ? "on" : "off"}, {"skipping", skip}, {"deform", deform}, {"median_ms", med},
                                           {"block_medians_ms", blockMedians}, {"min_ms", *mn}, {"max_ms", *mx}, {"first_ms", firstMs},
                                           {"frames", int(all.size())}, {"sample_distance", o.sampleDistance}, {"gl_renderer", glRenderer}});
                if (!o.outdir.isEmpty()) {
                    off.draw(canonical, s, &error);
                    off.image().save(QDir(o.outdir).filePath(name + QStringLiteral(".png")));
                }
            }
    std::printf("\nGL: %s | window %dx%d | sample distance %.3g x min spacing | jitter off | offscreen FBO\n", qPrintable(glRenderer), o.size, o.size, o.sampleDistance);
    if (!o.outdir.isEmpty()) {
        const QString path = QDir(o.outdir).filePath(QStringLiteral("palpate_render_%1_%2.json").arg(dims, dtype));
        QFile f(path);
        if (f.open(QIODevice::WriteOnly))
            f.write(QJsonDocument(QJsonObject{{"summary", summary}}).toJson());
        std::printf("JSON: %s\n", qPrintable(path));
    }
    return 0;
}

const bool registered = registerCommand(QStringLiteral("render"), QStringLiteral("GL ray caster under ../shared/bench/PROTOCOL.md"), runRender);

} // namespace
} // namespace palpate::bench
