// SPDX-License-Identifier: MIT
#include "app/commandline.h"

#include "core/io/rawparametertext.h"

#include <QCommandLineParser>
#include <QFileInfo>
#include <QRegularExpression>

namespace palpate {

CommandLine parseCommandLine(const QStringList &arguments)
{
    CommandLine cl;
    QCommandLineParser p;
    p.setApplicationDescription(QStringLiteral(
        "Palpate: inspect CT/MRI volumes with GPU ray casting and deform them interactively.\n"
        "With no FILE it opens the built-in Shepp-Logan head phantom. FILE may be a RAW, DEN, DICOM file or\n"
        "folder, DICOMDIR, NIfTI (.nii, .nii.gz, .hdr) or NRRD (.nrrd, .nhdr) volume, or phantom:NAME[:N]\n"
        "(shepp-logan, shell, orbital)."));
    p.addPositionalArgument(QStringLiteral("FILE"), QStringLiteral("Volume to open."), QStringLiteral("[FILE]"));
    const QCommandLineOption help(
        { QStringLiteral("h"), QStringLiteral("help") }, QStringLiteral("Show this help and exit."));
    const QCommandLineOption version(
        { QStringLiteral("v"), QStringLiteral("version") }, QStringLiteral("Show the version and exit."));
    const QCommandLineOption info(QStringLiteral("info"),
        QStringLiteral("Load FILE without a window and print its dims, type, geometry, range and metadata."));
    const QCommandLineOption json(QStringLiteral("json"), QStringLiteral("With --info: print JSON."));
    const QCommandLineOption render(
        QStringLiteral("render"), QStringLiteral("Render FILE offscreen into PNG and exit."), QStringLiteral("PNG"));
    const QCommandLineOption size(
        QStringLiteral("size"), QStringLiteral("With --render: image size (default 512x512)."), QStringLiteral("WxH"));
    const QCommandLineOption view(QStringLiteral("view"),
        QStringLiteral("With --render: anterior, posterior, left, right, superior or inferior."),
        QStringLiteral("VIEW"));
    const QCommandLineOption blend(QStringLiteral("blend"),
        QStringLiteral("With --render: composite, mip, minip, average or iso."), QStringLiteral("MODE"));
    const QCommandLineOption tf(
        QStringLiteral("tf"), QStringLiteral("Transfer function JSON to use."), QStringLiteral("FILE"));
    const QCommandLineOption convert(QStringLiteral("convert"),
        QStringLiteral("Write FILE as OUT (.nrrd, .nii or .nii.gz) with its geometry and exit."),
        QStringLiteral("OUT"));
    const QCommandLineOption session(
        QStringLiteral("session"), QStringLiteral("Open a saved session (.palpate)."), QStringLiteral("FILE"));
    const QCommandLineOption rawDims(
        QStringLiteral("raw-dims"), QStringLiteral("Headerless RAW: dimensions."), QStringLiteral("WxHxD"));
    const QCommandLineOption rawType(QStringLiteral("raw-type"),
        QStringLiteral("Headerless RAW: uint8, int8, uint16, int16, uint32, int32 or float32."),
        QStringLiteral("TYPE"));
    const QCommandLineOption rawEndian(QStringLiteral("raw-endian"),
        QStringLiteral("Headerless RAW: little (default) or big."), QStringLiteral("ORDER"));
    const QCommandLineOption rawSkip(
        QStringLiteral("raw-skip"), QStringLiteral("Headerless RAW: header bytes to skip."), QStringLiteral("BYTES"));
    const QCommandLineOption rawSpacing(QStringLiteral("raw-spacing"),
        QStringLiteral("Headerless RAW: voxel spacing in mm."), QStringLiteral("SX,SY,SZ"));
    const QCommandLineOption series(QStringLiteral("series"),
        QStringLiteral("DICOM: the series to load when a folder holds several."), QStringLiteral("ID"));
    const QCommandLineOption strokes(QStringLiteral("strokes"),
        QStringLiteral("Apply the strokes in STROKES.json to FILE without a window (needs --save-deformation)."),
        QStringLiteral("STROKES.json"));
    const QCommandLineOption saveDeformation(QStringLiteral("save-deformation"),
        QStringLiteral("With --strokes: write the deformation state (NRRD) the GUI loads."),
        QStringLiteral("OUT.nrrd"));
    const QCommandLineOption exportField(QStringLiteral("export-field"),
        QStringLiteral("With --strokes: also export the inverse displacement field for ITK / 3D Slicer."),
        QStringLiteral("OUT"));
    p.addOptions({ help, version, info, json, render, size, view, blend, tf, convert, session, rawDims, rawType,
        rawEndian, rawSkip, rawSpacing, series, strokes, saveDeformation, exportField });
    const PacsOptions pacs;
    pacs.addTo(p);
    // Without a Q*Application (none exists yet) Qt writes "<executable_name>" in the usage line: name the real one.
    const QString exe = arguments.isEmpty() ? QStringLiteral("palpate") : QFileInfo(arguments.front()).fileName();
    cl.helpText = p.helpText().replace(QStringLiteral("<executable_name>"), exe);

    auto fail = [&cl](const QString &why) {
        cl.mode = CommandLine::Mode::Error;
        cl.error = why;
        return cl;
    };
    if (!p.parse(arguments))
        return fail(p.errorText());
    if (p.isSet(help)) {
        cl.mode = CommandLine::Mode::Help;
        return cl;
    }
    if (p.isSet(version)) {
        cl.mode = CommandLine::Mode::Version;
        return cl;
    }
    const QStringList positional = p.positionalArguments();
    if (positional.size() > 1)
        return fail(QStringLiteral("expected at most one FILE, got %1").arg(positional.size()));
    cl.input = positional.value(0);
    cl.json = p.isSet(json);
    cl.view = p.value(view);
    cl.blend = p.value(blend);
    cl.transferFunction = p.value(tf);
    cl.session = p.value(session);
    cl.load.seriesId = p.value(series);

    if (p.isSet(size)) {
        const QStringList wh = p.value(size).split(QRegularExpression(QStringLiteral("[x×,]")));
        bool okW = false, okH = false;
        const int w = wh.value(0).toInt(&okW), h = wh.value(1).toInt(&okH);
        if (wh.size() != 2 || !okW || !okH || w < 1 || h < 1 || w > 16384 || h > 16384)
            return fail(QStringLiteral("--size expects WxH between 1 and 16384, got \"%1\"").arg(p.value(size)));
        cl.size = QSize(w, h);
    }
    const std::pair<const QCommandLineOption *, const char *> rawOptions[] = { { &rawDims, "dims" },
        { &rawType, "type" }, { &rawEndian, "endian" }, { &rawSkip, "skip" }, { &rawSpacing, "spacing" } };
    for (const auto &[option, key] : rawOptions) {
        QString error;
        if (p.isSet(*option) && !setRawParameter(cl.load.raw, QString::fromLatin1(key), p.value(*option), &error))
            return fail(error);
    }

    if (p.isSet(strokes)) {
        // --render goes with --strokes (an image of the result); the other modes do not.
        if (p.isSet(info) || p.isSet(convert) || pacs.anySet(p))
            return fail(QStringLiteral("--strokes cannot be combined with --info, --convert or the PACS commands"));
        if (!p.isSet(saveDeformation))
            return fail(QStringLiteral("--strokes needs --save-deformation OUT.nrrd"));
        cl.mode = CommandLine::Mode::Strokes;
        cl.strokes = p.value(strokes);
        cl.saveDeformation = p.value(saveDeformation);
        cl.exportField = p.value(exportField);
        cl.output = p.value(render);
        return cl;
    }
    if (p.isSet(saveDeformation) || p.isSet(exportField))
        return fail(QStringLiteral("--save-deformation and --export-field go with --strokes"));
    const int modes = int(p.isSet(info)) + int(p.isSet(render)) + int(p.isSet(convert));
    if (modes > 1 || (modes == 1 && pacs.anySet(p)))
        return fail(QStringLiteral("--info, --render, --convert and the PACS commands cannot be combined"));
    if (pacs.anySet(p)) {
        if (const QString why = pacs.apply(p, cl); !why.isEmpty())
            return fail(why);
        return cl;
    }
    if (p.isSet(info)) {
        cl.mode = CommandLine::Mode::Info;
        if (cl.input.isEmpty())
            return fail(QStringLiteral("--info needs a FILE"));
    } else if (p.isSet(render)) {
        cl.mode = CommandLine::Mode::Render;
        cl.output = p.value(render);
    } else if (p.isSet(convert)) {
        cl.mode = CommandLine::Mode::Convert;
        cl.output = p.value(convert);
        if (cl.input.isEmpty())
            return fail(QStringLiteral("--convert needs an input FILE"));
    }
    return cl;
}

} // namespace palpate
