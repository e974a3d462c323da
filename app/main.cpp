// SPDX-License-Identifier: MIT
#include "app/commandline.h"
#include "app/guiapplication.h"
#include "app/headlesscommands.h"

#include <QCoreApplication>
#include <QGuiApplication>

#include <cstdio>
#include <memory>

using namespace palpate;

int main(int argc, char **argv)
{
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    const CommandLine cl = parseCommandLine(arguments);

    switch (cl.mode) {
    case CommandLine::Mode::Help:
        std::fputs(qPrintable(cl.helpText), stdout);
        return 0;
    case CommandLine::Mode::Version:
        std::printf("palpate %s\n", PALPATE_VERSION);
        return 0;
    case CommandLine::Mode::Error:
        std::fprintf(stderr, "palpate: %s\nTry 'palpate --help'.\n", qPrintable(cl.error));
        return 2;
    case CommandLine::Mode::Info: {
        QCoreApplication app(argc, argv);
        return runInfoCommand(cl);
    }
    case CommandLine::Mode::Convert: {
        QCoreApplication app(argc, argv);
        return runConvertCommand(cl);
    }
    case CommandLine::Mode::PacsEcho:
    case CommandLine::Mode::PacsFind:
    case CommandLine::Mode::PacsGet: {
        QCoreApplication app(argc, argv);
        return runPacsCommand(cl);
    }
    case CommandLine::Mode::Render: {
        configureOpenGLFormat();
        QGuiApplication app(argc, argv);
        return runRenderCommand(cl);
    }
    case CommandLine::Mode::Strokes: {
        if (!cl.needsGuiApplication()) {
            QCoreApplication app(argc, argv);
            return runStrokesCommand(cl);
        }
        configureOpenGLFormat();
        QGuiApplication app(argc, argv);
        return runStrokesCommand(cl);
    }
    case CommandLine::Mode::Gui:
        break;
    }
    return runGui(argc, argv, cl);
}
