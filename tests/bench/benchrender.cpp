// SPDX-License-Identifier: MIT
// palpate-bench render: the GL ray caster under ../shared/bench/PROTOCOL.md, so its figures stand beside
// vtk_peer.py's (VTK 9.1's GPU ray caster) from one run on one machine.
#include "benchprotocol.h"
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
    QStringList shading { QStringLiteral("off"), QStringLiteral("on") };
    QStringList blend { QStringLiteral("composite"), QStringLiteral("mip") };
    QStringList skipping { QStringLiteral("on"), QStringLiteral("off") };
    QStringList deform { QStringLiteral("off") }; // "on": userGrabs() (benchprotocol.h), k = 3
    int grabs = 1;
    double grabRadius = 20.0;
    double grabDrag = 10.0;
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

bool parse(const QStringList &args, Options &o)
{
    for (int i = 0; i < args.size(); ++i) {
        const QString &a = args[i];
        const QString next = i + 1 < args.size() ? args[i + 1] : QString();
        auto take = [&]() {
            ++i;
            return next;
        };
        if (a == QLatin1String("--raw"))
            o.raw = take();
        else if (a == QLatin1String("--shading"))
            o.shading = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--blend"))
            o.blend = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--skipping"))
            o.skipping = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--deform"))
            o.deform = take().split(QLatin1Char(','));
        else if (a == QLatin1String("--grabs"))
            o.grabs = take().toInt();
        else if (a == QLatin1String("--grab-radius"))
            o.grabRadius = take().toDouble();
        else if (a == QLatin1String("--grab-drag"))
            o.grabDrag = take().toDouble();
        else if (a == QLatin1String("--frames"))
            o.frames = take().toInt();
        else if (a == QLatin1String("--min-frames"))
            o.minFrames = take().toInt();
        else if (a == QLatin1String("--warmup"))
            o.warmup = take().toInt();
        else if (a == QLatin1String("--repeats"))
            o.repeats = take().toInt();
        else if (a == QLatin1String("--max-seconds"))
            o.maxSeconds = take().toDouble();
        else if (a == QLatin1String("--sample-distance"))
            o.sampleDistance = take().toDouble();
        else if (a == QLatin1String("--unit-distance"))
            o.unitDistance = take().toDouble();
        else if (a == QLatin1String("--azimuth-step"))
            o.azimuthStep = take().toDouble();
        else if (a == QLatin1String("--size"))
            o.size = take().toInt();
        else if (a == QLatin1String("--outdir"))
            o.outdir = take();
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
        std::fprintf(stderr,
            "usage: palpate-bench render --raw name_WxHxD_type.raw [--shading off,on] [--blend "
            "composite,mip,minip,average,iso]\n"
            "       [--skipping on,off] [--deform off,on] [--grabs 1] [--grab-radius 20] [--grab-drag 10] [--frames "
            "15] [--warmup 3] [--repeats 2] [--sample-distance 0.5]\n"
            "       [--unit-distance 1] [--size 512] [--outdir DIR]\n");
        return 2;
    }
    QString error;
    const VolumePtr volume = readProtocolRaw(o.raw, &error);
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
    const QString glRenderer = QString::fromLatin1(
        reinterpret_cast<const char *>(QOpenGLContext::currentContext()->functions()->glGetString(GL_RENDERER)));
    const QString dims = QStringLiteral("%1x%2x%3").arg(volume->dims().x).arg(volume->dims().y).arg(volume->dims().z);
    const QString dtype = voxelTypeName(volume->voxelType());
    if (!o.outdir.isEmpty())
        QDir().mkpath(o.outdir);

    QJsonArray summary;
    bool first = true;
    QString grabText;
    const DisplacementField field = userGrabs(volume->geometry(), o.grabs, o.grabRadius, o.grabDrag, &grabText);
    if (o.deform.contains(QLatin1String("on")))
        std::printf("deformation: %s, max |u| %.2f mm\n", qPrintable(grabText), double(field.maxMagnitude()));
    TimingOptions timing;
    timing.frames = o.frames;
    timing.minFrames = o.minFrames;
    timing.warmup = o.warmup;
    timing.repeats = o.repeats;
    timing.maxSeconds = o.maxSeconds;
    timing.azimuthStep = o.azimuthStep;
    // Deformation innermost: its off/on pair runs back to back, so their ratio sees the same machine load.
    for (const QString &blend : o.blend)
        for (const QString &shade : o.shading)
            for (const QString &skip : o.skipping)
                for (const QString &deform : o.deform) {
                    const bool projection = blend != QLatin1String("composite") && blend != QLatin1String("iso");
                    // The projections are not shaded: run them once per skipping setting.
                    if (projection && shade != o.shading.front())
                        continue;
                    RenderSettings s;
                    if (blend == QLatin1String("mip"))
                        s.blendMode = BlendMode::Maximum;
                    else if (blend == QLatin1String("minip"))
                        s.blendMode = BlendMode::Minimum;
                    else if (blend == QLatin1String("average"))
                        s.blendMode = BlendMode::Average;
                    else if (blend == QLatin1String("composite"))
                        s.blendMode = BlendMode::Composite;
                    else if (blend == QLatin1String("iso")) {
                        s.blendMode = BlendMode::Isosurface;
                        s.isoValue = volume->histogram().percentile(0.9); // as `palpate FILE --render --blend iso`
                    } else {
                        std::fprintf(
                            stderr, "unknown blend mode %s (composite, mip, minip, average, iso)\n", qPrintable(blend));
                        return 2;
                    }
                    s.shading = !projection && shade == QLatin1String("on");
                    s.emptySpaceSkipping = skip == QLatin1String("on");
                    s.jitter = false;
                    s.sampleDistance = o.sampleDistance;
                    s.opacityUnitDistance = o.unitDistance;
                    const bool deformed = deform == QLatin1String("on");
                    off.renderer().setDisplacementField(deformed ? &field : nullptr);
                    QString name
                        = QStringLiteral("palpate_%1_%2_%3_shade%4_skip%5")
                              .arg(dims, dtype, blend, s.shading ? QStringLiteral("on") : QStringLiteral("off"), skip);
                    if (deformed)
                        name += QStringLiteral("_deform");

                    const Camera canonical = protocolCamera(*volume);
                    const FrameTiming ft = timeFrames(off, *volume, s, timing);
                    if (first)
                        std::printf("first frame incl. volume upload and brick ranges: %.1f ms\n", ft.firstMs);
                    first = false;
                    const double med = ft.medianMs;
                    const std::vector<double> &meds = ft.blockMedians;
                    QJsonArray blockMedians;
                    for (double m : meds)
                        blockMedians.append(m);
                    std::printf("%-58s median %8.1f ms  (%d frames, blocks %s)  %6.2f fps  first %.0f ms  empty bricks "
                                "%.0f%%  deformed cells %.0f%%\n",
                        qPrintable(name), med, ft.frames, qPrintable([&] {
                            QStringList b;
                            for (double m : meds)
                                b << QString::number(m, 'f', 1);
                            return b.join(QLatin1Char('/'));
                        }()),
                        1000.0 / med, ft.firstMs, 100.0 * off.renderer().emptyBrickFraction(),
                        deformed ? 100.0 * off.renderer().deformedCellFraction(s.shading) : 0.0);
                    std::fflush(stdout);
                    summary.append(QJsonObject { { "name", name }, { "dims", dims }, { "dtype", dtype },
                        { "blend", blend }, { "shade", s.shading ? "on" : "off" }, { "skipping", skip },
                        { "deform", deform }, { "median_ms", med }, { "block_medians_ms", blockMedians },
                        { "min_ms", ft.minMs }, { "max_ms", ft.maxMs }, { "first_ms", ft.firstMs },
                        { "frames", ft.frames }, { "deformation", deformed ? grabText : QString() },
                        { "sample_distance", o.sampleDistance }, { "gl_renderer", glRenderer } });
                    if (!o.outdir.isEmpty()) {
                        off.draw(canonical, s, &error);
                        off.image().save(QDir(o.outdir).filePath(name + QStringLiteral(".png")));
                    }
                }
    std::printf("\nGL: %s | window %dx%d | sample distance %.3g x min spacing | jitter off | offscreen FBO\n",
        qPrintable(glRenderer), o.size, o.size, o.sampleDistance);
    if (!o.outdir.isEmpty()) {
        const QString path = QDir(o.outdir).filePath(QStringLiteral("palpate_render_%1_%2.json").arg(dims, dtype));
        QFile f(path);
        if (f.open(QIODevice::WriteOnly))
            f.write(QJsonDocument(QJsonObject { { "summary", summary } }).toJson());
        std::printf("JSON: %s\n", qPrintable(path));
    }
    return 0;
}

const bool registered = registerCommand(
    QStringLiteral("render"), QStringLiteral("GL ray caster under ../shared/bench/PROTOCOL.md"), runRender);

} // namespace
} // namespace palpate::bench
