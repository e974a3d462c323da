// SPDX-License-Identifier: MIT
// palpate FILE --strokes STROKES.json --save-deformation OUT.nrrd [--render OUT.png [--view V]] [--export-field OUT]
// [--tf TF.json]: the strokes applied headlessly through the engine the GUI uses, with the grid, TF and stiffness
// the GUI would give FILE on opening it (Workspace::setVolume), then the state written (loadable in the GUI).
#include "app/headlesscommands.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationexport.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/deformationstatefile.h"
#include "core/deform/inversedisplacement.h"
#include "core/deform/strokeplayer.h"
#include "core/deform/strokescript.h"
#include "core/io/volumeloader.h"
#include "ui/window/preferences.h"

#include <QFile>

#include <cstdio>

namespace palpate {

int runStrokesCommand(const CommandLine &cl)
{
    // Everything that can be wrong with the request is found before anything is written: exit 2.
    QFile file(cl.strokes);
    if (!file.open(QIODevice::ReadOnly)) {
        std::fprintf(stderr, "palpate: %s: %s\n", qPrintable(cl.strokes), qPrintable(file.errorString()));
        return 2;
    }
    const QByteArray json = file.readAll();
    if (!cl.exportField.isEmpty() && !DeformationExport::formatForPath(cl.exportField)) {
        std::fprintf(stderr, "palpate: --export-field %s: the file name must end in .nrrd, .mha or .nii.gz\n",
            qPrintable(cl.exportField));
        return 2;
    }
    const LoadResult r = loadVolume(inputSource(cl), cl.load);
    if (!r.ok()) {
        std::fprintf(stderr, "palpate: %s\n", qPrintable(r.message()));
        return 1;
    }
    const std::optional<TransferFunction> loadedTf = commandLineTransferFunction(cl, *r.volume);
    if (!loadedTf)
        return 2;
    const TransferFunction &tf = *loadedTf;
    QString error;
    const auto strokes = StrokeScript::parse(json, r.volume->geometry(), &error);
    if (!strokes) {
        std::fprintf(stderr, "palpate: %s: %s\n", qPrintable(cl.strokes), qPrintable(error));
        return 2;
    }

    const VolumeGeometry &g = r.volume->geometry();
    DeformationEngine engine(g, Preferences::load().gridNodes);
    engine.setMaterialSource(r.volume, tf);
    for (const ScriptedStroke &s : *strokes)
        StrokePlayer::play(engine, s);

    if (!DeformationStateFile::save(cl.saveDeformation, engine.state(), &error)) {
        std::fprintf(stderr, "palpate: %s\n", qPrintable(error));
        return 1;
    }
    if (!cl.exportField.isEmpty()) {
        const InverseDisplacement inv
            = InverseDisplacement::compute(engine.field(), g, InverseDisplacement::defaultDims(g));
        if (!DeformationExport::write(cl.exportField, inv, &error)) {
            std::fprintf(stderr, "palpate: %s\n", qPrintable(error));
            return 1;
        }
    }
    if (!cl.output.isEmpty())
        return renderToPng(cl, r.volume, tf, &engine.field());
    return 0;
}

} // namespace palpate
