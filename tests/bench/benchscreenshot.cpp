// SPDX-License-Identifier: MIT
// palpate-bench screenshot OUT.png [FILE] [--size WxH]: the whole main window on a volume (default the Shepp–Logan
// phantom) once it has refined, for documentation and for eyeballing a build on a headless machine.
#include "benchregistry.h"

#include "ui/views/volumeview.h"
#include "ui/window/mainwindow.h"

#include <QApplication>
#include <QElapsedTimer>

#include <cstdio>

namespace {

int runScreenshot(const QStringList &args)
{
    if (args.isEmpty()) {
        std::fprintf(stderr, "usage: palpate-bench screenshot OUT.png [FILE] [--size WxH]\n");
        return 2;
    }
    const QString out = args[0];
    QString input = QStringLiteral("phantom:shepp-logan");
    QSize size(1440, 900);
    for (int i = 1; i < args.size(); ++i) {
        if (args[i] == u"--size" && i + 1 < args.size()) {
            const QStringList wh = args[++i].split(QLatin1Char('x'));
            size = QSize(wh.value(0).toInt(), wh.value(1).toInt());
        } else {
            input = args[i];
        }
    }
    palpate::MainWindow window;
    window.resize(size);
    window.show();
    if (!window.openVolumeQuietly(input).ok()) {
        std::fprintf(stderr, "cannot open %s: %s\n", qPrintable(input), qPrintable(window.lastError()));
        return 1;
    }
    QElapsedTimer t;
    t.start();
    while (t.elapsed() < 3000)
        QApplication::processEvents(QEventLoop::AllEvents, 50);
    const QImage img = window.grab().toImage();
    if (!img.save(out)) {
        std::fprintf(stderr, "cannot write %s\n", qPrintable(out));
        return 1;
    }
    std::printf("wrote %s (%dx%d)\n", qPrintable(out), img.width(), img.height());
    return 0;
}

const bool registered = palpate::bench::registerCommand(
    QStringLiteral("screenshot"), QStringLiteral("the main window on a volume, as a PNG"), runScreenshot);

} // namespace
