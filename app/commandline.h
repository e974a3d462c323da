// SPDX-License-Identifier: MIT
#pragma once

#include "app/pacsoptions.h"
#include "core/io/loadoptions.h"

#include <QSize>
#include <QString>
#include <QStringList>

#include <optional>

namespace palpate {

// What the user asked for on the command line.
struct CommandLine
{
    enum class Mode { Gui, Info, Render, Convert, Strokes, Help, Version, Error, PacsEcho, PacsFind, PacsGet };

    Mode mode = Mode::Gui;
    QString input; // file, folder or phantom:NAME; empty = the Shepp–Logan phantom
    QString output; // --render PNG or --convert OUT
    bool json = false; // --info --json
    QSize size { 512, 512 };
    QString view; // anterior, posterior, left, right, superior, inferior
    QString blend; // composite, mip, minip, average, iso
    QString transferFunction; // --tf FILE.json
    QString session; // --session FILE.palpate
    QString strokes; // --strokes STROKES.json
    QString saveDeformation; // --save-deformation OUT.nrrd (with --strokes)
    QString exportField; // --export-field OUT.nii.gz|.nrrd|.mha (with --strokes)
    LoadOptions load;
    PacsCommandLine pacs; // --pacs-echo, --pacs-find, --pacs-get
    QString helpText;
    QString error;

    // Which Qt application class this mode needs (the GUI one only for the window).
    bool needsGui() const { return mode == Mode::Gui; }
    bool needsGuiApplication() const
    {
        return mode == Mode::Render || mode == Mode::Gui || (mode == Mode::Strokes && !output.isEmpty());
    }
};

// Parses argv without needing a Q*Application (so the right one can be created afterwards).
CommandLine parseCommandLine(const QStringList &arguments);

} // namespace palpate
