// SPDX-License-Identifier: MIT
#include "core/phantom/phantomsource.h"

#include "core/phantom/hydrogenorbital.h"
#include "core/phantom/shepplogan.h"
#include "core/phantom/sphericalshell.h"

namespace palpate {

namespace {

struct PhantomEntry
{
    const char *name;
    int defaultSize;
    VolumePtr (*make)(int, QString *);
};

constexpr PhantomEntry kPhantoms[] = {
    { "shepp-logan", 256, &sheppLogan3D },
    { "shell", 128, &sphericalShell },
    { "orbital", 128, &hydrogenOrbital },
};

} // namespace

bool isPhantomSourceName(const QString &source)
{
    return source.startsWith(QStringLiteral("phantom:"), Qt::CaseInsensitive);
}

QStringList phantomNames()
{
    QStringList names;
    for (const PhantomEntry &p : kPhantoms)
        names << QString::fromLatin1(p.name);
    return names;
}

LoadResult loadPhantom(const QString &source)
{
    const QStringList parts = source.split(QLatin1Char(':'));
    if (parts.size() < 2 || parts.size() > 3 || !isPhantomSourceName(source))
        return LoadResult::failure(source, QStringLiteral("a phantom is named phantom:NAME[:N]"));
    const QString name = parts[1].toLower();
    for (const PhantomEntry &p : kPhantoms) {
        if (name != QLatin1String(p.name))
            continue;
        int n = p.defaultSize;
        if (parts.size() == 3) {
            bool ok = false;
            n = parts[2].toInt(&ok);
            if (!ok)
                return LoadResult::failure(source, QStringLiteral("phantom size \"%1\" is not a number").arg(parts[2]));
        }
        QString error;
        LoadResult r;
        r.path = source;
        r.volume = p.make(n, &error);
        if (!r.volume)
            r.error = error;
        else
            r.volume->metadata.insert(QStringLiteral("source"), source);
        return r;
    }
    return LoadResult::failure(source,
        QStringLiteral("unknown phantom \"%1\" (known: %2)").arg(parts[1], phantomNames().join(QStringLiteral(", "))));
}

} // namespace palpate
