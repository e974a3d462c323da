// SPDX-License-Identifier: MIT
#include "app/headlesscommands.h"
#include "core/io/savefilecommit.h"

#include "core/io/volumeloader.h"
#include "core/raycast/camera.h"
#include "core/raycast/rendersettings.h"
#include "core/tf/initialtransferfunction.h"
#include "render/offscreenrenderer.h"

#include <QImage>
#include <QImageWriter>
#include <QSaveFile>

#include <cstdio>
#include <optional>

namespace palpate {

namespace {

std::optional<StandardView> parseView(const QString &name)
{
    const QString n = name.toLower();
    if (n.isEmpty() || n == u"anterior")
        return StandardView::Anterior;
    if (n == u"posterior")
        return StandardView::Posterior;
    if (n == u"left")
        return StandardView::Left;
    if (n == u"right")
        return StandardView::Right;
    if (n == u"superior")
        return StandardView::Superior;
    if (n == u"inferior")
        return StandardView::Inferior;
    return std::nullopt;
}

std::optional<BlendMode> parseBlend(const QString &name)
{
    const QString n = name.toLower();
    if (n.isEmpty() || n == u"composite")
        return BlendMode::Composite;
    if (n == u"mip" || n == u"maximum")
        return BlendMode::Maximum;
    if (n == u"minip" || n == u"minimum")
        return BlendMode::Minimum;
    if (n == u"average")
        return BlendMode::Average;
    if (n == u"iso" || n == u"isosurface")
        return BlendMode::Isosurface;
    return std::nullopt;
}

} // namespace

int renderToPng(
    const CommandLine &cl, ConstVolumePtr volume, const TransferFunction &tf, const DisplacementField *field)
{
    const auto view = parseView(cl.view);
    if (!view) {
        std::fprintf(stderr,
            "palpate: --view: unknown view \"%s\" (anterior, posterior, left, right, superior, inferior)\n",
            qPrintable(cl.view));
        return 2;
    }
    const auto blend = parseBlend(cl.blend);
    if (!blend) {
        std::fprintf(stderr, "palpate: --blend: unknown mode \"%s\" (composite, mip, minip, average, iso)\n",
            qPrintable(cl.blend));
        return 2;
    }
    RenderSettings settings;
    settings.blendMode = *blend;
    if (settings.blendMode == BlendMode::Isosurface)
        settings.isoValue = volume->histogram().percentile(0.9);
    const VolumeGeometry &g = volume->geometry();
    const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
    const double radius = 0.5 * glm::length(g.boxSizeMm());
    Camera camera;
    camera.setStandardView(*view, centre, radius);

    QString error;
    const QImage image = renderOffscreen(std::move(volume), tf, camera, settings, cl.size, &error, field);
    if (image.isNull()) {
        std::fprintf(stderr, "palpate: cannot render: %s\n", qPrintable(error));
        return 1;
    }
    // Through QSaveFile, so a full disk never leaves half a PNG where an old one was.
    QSaveFile file(cl.output);
    QImageWriter writer(&file, "png");
    if (!file.open(QIODevice::WriteOnly) || !writer.write(image) || !commitSaveFile(file)) {
        const QString why = writer.error() != QImageWriter::UnknownError ? writer.errorString() : file.errorString();
        std::fprintf(stderr, "palpate: cannot write %s: %s\n", qPrintable(cl.output), qPrintable(why));
        return 1;
    }
    return 0;
}

int runRenderCommand(const CommandLine &cl)
{
    if (!parseView(cl.view) || !parseBlend(cl.blend))
        return renderToPng(cl, nullptr, TransferFunction(), nullptr); // says which option is wrong
    const LoadResult r = loadVolume(inputSource(cl), cl.load);
    if (!r.ok()) {
        std::fprintf(stderr, "palpate: %s\n", qPrintable(r.message()));
        return 1;
    }
    const std::optional<TransferFunction> tf = commandLineTransferFunction(cl, *r.volume);
    if (!tf)
        return 1;
    return renderToPng(cl, r.volume, *tf, nullptr);
}

std::optional<TransferFunction> commandLineTransferFunction(const CommandLine &cl, const Volume &volume)
{
    if (cl.transferFunction.isEmpty())
        return initialTransferFunction(volume);
    QString error;
    const auto loaded = TransferFunction::loadFromFile(cl.transferFunction, &error);
    if (!loaded)
        std::fprintf(stderr, "palpate: %s: %s\n", qPrintable(cl.transferFunction), qPrintable(error));
    return loaded;
}

} // namespace palpate
