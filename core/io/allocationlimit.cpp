// SPDX-License-Identifier: MIT
#include "core/io/allocationlimit.h"

#include <QFile>

#include <unistd.h>

#include <algorithm>
#include <limits>

namespace palpate {

namespace {

std::int64_t physicalMemory()
{
    const long pages = sysconf(_SC_PHYS_PAGES);
    const long pageSize = sysconf(_SC_PAGESIZE);
    std::int64_t bytes = pages > 0 && pageSize > 0 ? std::int64_t(pages) * pageSize : std::int64_t(8) << 30;
    // A container's cgroup limit is what the process can really have.
    QFile cg(QStringLiteral("/sys/fs/cgroup/memory.max"));
    if (cg.open(QIODevice::ReadOnly)) {
        bool ok = false;
        const qint64 limit = cg.readAll().trimmed().toLongLong(&ok); // "max" when unlimited
        if (ok && limit > 0)
            bytes = std::min<std::int64_t>(bytes, limit);
    }
    return bytes;
}

QString mib(std::int64_t bytes)
{
    return QString::number(double(bytes) / (1024.0 * 1024.0), 'f', 1);
}

} // namespace

std::int64_t volumeByteLimit()
{
    bool ok = false;
    const qint64 mb = qEnvironmentVariable("PALPATE_MAX_VOLUME_MB").toLongLong(&ok);
    if (ok && mb > 0 && mb < (std::numeric_limits<std::int64_t>::max() >> 20))
        return std::int64_t(mb) << 20;
    static const std::int64_t physical = physicalMemory();
    return physical / 4 * 3;
}

QString checkVolumeAllocation(std::int64_t bytes, const QString &what)
{
    const std::int64_t limit = volumeByteLimit();
    if (bytes >= 0 && bytes <= limit)
        return {};
    return QStringLiteral("%1 needs %2 MiB, more than the %3 MiB this machine can give one volume "
                          "(set PALPATE_MAX_VOLUME_MB to change the limit)")
        .arg(what, bytes < 0 ? QStringLiteral("more than 2^63") : mib(bytes), mib(limit));
}

bool deflateCanHold(std::int64_t compressedBytes, std::int64_t decompressedBytes)
{
    if (compressedBytes < 0 || decompressedBytes < 0)
        return false;
    // Small slack for the stream and file headers of tiny files.
    return decompressedBytes / kMaxDeflateRatio <= compressedBytes + 64;
}

} // namespace palpate
