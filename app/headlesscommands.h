// SPDX-License-Identifier: MIT
#pragma once

#include "app/commandline.h"
#include "core/deform/displacementfield.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <optional>

namespace palpate {

// The command-line modes that run without a window. Each returns the process exit code and prints errors
// (naming the file and the reason) to stderr.
int runInfoCommand(const CommandLine &cl);
int runConvertCommand(const CommandLine &cl);
int runRenderCommand(const CommandLine &cl);
int runStrokesCommand(
    const CommandLine &cl); // --strokes S.json --save-deformation OUT.nrrd [--render PNG] [--export-field OUT]
// The image --render writes, with `field` deforming the volume when given (shared by --render and --strokes).
int renderToPng(
    const CommandLine &cl, ConstVolumePtr volume, const TransferFunction &tf, const DisplacementField *field);
int runPacsCommand(const CommandLine &cl); // --pacs-echo, --pacs-find, --pacs-get

// The TF the GUI would open `volume` with, or --tf's file; nullopt (the reason on stderr) when that file is bad.
std::optional<TransferFunction> commandLineTransferFunction(const CommandLine &cl, const Volume &volume);

// The volume the command line names: FILE, or the Shepp-Logan phantom when there is none.
QString inputSource(const CommandLine &cl);

} // namespace palpate
