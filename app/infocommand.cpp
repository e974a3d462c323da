// SPDX-License-Identifier: MIT
#include "app/headlesscommands.h"

#include "core/io/volumeinfo.h"
#include "core/io/volumeloader.h"

#include <QJsonDocument>

#include <cstdio>

namespace palpate {

QString inputSource(const CommandLine &cl)
{
    return cl.input.isEmpty() ? QStringLiteral("phantom:shepp-logan") : cl.input;
}

int runInfoCommand(const CommandLine &cl)
{
    const LoadResult r = loadVolume(inputSource(cl), cl.load);
    if (!r.ok()) {
        std::fprintf(stderr, "palpate: %s\n", qPrintable(r.message()));
        if (r.needsRawParameters)
            std::fprintf(stderr,
                "palpate: give --raw-dims WxHxD and --raw-type TYPE (and --raw-endian, --raw-skip, --raw-spacing if "
                "needed)\n");
        return 1;
    }
    for (const QString &w : r.warnings)
        std::fprintf(stderr, "palpate: warning: %s\n", qPrintable(w));
    if (cl.json) {
        const QByteArray out
            = QJsonDocument(volumeInfoJson(*r.volume, inputSource(cl))).toJson(QJsonDocument::Indented);
        std::fwrite(out.constData(), 1, std::size_t(out.size()), stdout);
    } else {
        std::fputs(qPrintable(volumeInfoText(*r.volume, inputSource(cl))), stdout);
    }
    return 0;
}

} // namespace palpate
