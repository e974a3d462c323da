// SPDX-License-Identifier: MIT
// palpate-bench: measures what README.md reports. Speed is measured here, never asserted in tests.
#include "benchregistry.h"

#include <QApplication>
#include <QSurfaceFormat>

#include <cstdio>

int main(int argc, char **argv)
{
    QSurfaceFormat format;
    format.setVersion(3, 3);
    format.setProfile(QSurfaceFormat::CoreProfile);
    format.setSamples(0);
    QSurfaceFormat::setDefaultFormat(format);
    QApplication app(argc, argv);
    QStringList args = app.arguments().mid(1);
    const auto &all = palpate::bench::commands();
    if (args.isEmpty() || !all.count(args.front())) {
        std::fprintf(stderr, "usage: palpate-bench COMMAND [options]\n\ncommands:\n");
        for (const auto &[name, cmd] : all)
            std::fprintf(stderr, "  %-10s %s\n", qPrintable(name), qPrintable(cmd.help));
        return args.isEmpty() ? 2 : (std::fprintf(stderr, "\nunknown command: %s\n", qPrintable(args.front())), 2);
    }
    const QString name = args.takeFirst();
    return all.at(name).run(args);
}
