// SPDX-License-Identifier: MIT
// palpate-bench load FILE [--raw-dims WxHxD --raw-type T --raw-endian E --raw-skip N --raw-spacing S]
// Loads through loadVolume (the path every caller uses) and prints the load time and the process's peak
// resident memory, the figure issue 2 bounds (a 512³ int16 RAW under 400 MiB).
#include "benchregistry.h"

#include "core/io/rawparametertext.h"
#include "core/io/volumeloader.h"

#include <QElapsedTimer>
#include <QFile>

#include <sys/resource.h>

#include <cstdio>

namespace {

// VmHWM from /proc/self/status in KiB, or getrusage's ru_maxrss (also KiB on Linux) where /proc is missing.
long peakRssKiB()
{
    QFile status(QStringLiteral("/proc/self/status"));
    if (status.open(QIODevice::ReadOnly)) {
        for (const QByteArray &line : status.readAll().split('\n')) {
            if (line.startsWith("VmHWM:"))
                return line.mid(6).trimmed().split(' ').front().toLong();
        }
    }
    rusage usage {};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_maxrss;
}

int runLoad(const QStringList &args)
{
    QString path;
    palpate::LoadOptions options;
    for (qsizetype i = 0; i < args.size(); ++i) {
        const QString &a = args[i];
        if (a.startsWith(QStringLiteral("--raw-")) && i + 1 < args.size()) {
            QString error;
            if (!palpate::setRawParameter(options.raw, a.mid(6), args[++i], &error)) {
                std::fprintf(stderr, "%s\n", qPrintable(error));
                return 2;
            }
        } else if (path.isEmpty() && !a.startsWith(QStringLiteral("--"))) {
            path = a;
        } else {
            std::fprintf(stderr,
                "usage: palpate-bench load FILE [--raw-dims WxHxD --raw-type T --raw-endian E "
                "--raw-skip N --raw-spacing S]\n");
            return 2;
        }
    }
    if (path.isEmpty()) {
        std::fprintf(stderr, "usage: palpate-bench load FILE [--raw-dims ...]\n");
        return 2;
    }
    const long before = peakRssKiB();
    QElapsedTimer timer;
    timer.start();
    const palpate::LoadResult r = palpate::loadVolume(path, options);
    const qint64 ms = timer.elapsed();
    const long peak = peakRssKiB();
    if (!r.ok()) {
        std::fprintf(stderr, "%s\n", qPrintable(r.message()));
        return 1;
    }
    const glm::ivec3 d = r.volume->dims();
    const double volumeMiB = double(r.volume->byteSize()) / (1024.0 * 1024.0);
    std::printf("file: %s\ndims: %dx%dx%d %s (%.1f MiB of voxels)\nload: %lld ms\n"
                "peak RSS: %.1f MiB (before loading: %.1f MiB; peak minus voxels: %.1f MiB)\n",
        qPrintable(path), d.x, d.y, d.z, qPrintable(palpate::voxelTypeName(r.volume->voxelType())), volumeMiB,
        qint64(ms), peak / 1024.0, before / 1024.0, peak / 1024.0 - volumeMiB);
    return 0;
}

const bool registered = palpate::bench::registerCommand(
    QStringLiteral("load"), QStringLiteral("load FILE via loadVolume; print load time and peak RSS"), runLoad);

} // namespace
