// SPDX-License-Identifier: MIT
#include "common/iofixtures.h"

#include <QDir>
#include <QFile>

namespace palpate::test {

QString writeTestFile(const QString &dir, const QString &name, const QByteArray &bytes)
{
    const QString path = QDir(dir).filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Truncate) || f.write(bytes) != bytes.size())
        return {};
    return path;
}

QByteArray readFileBytes(const QString &path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

bool writeFileBytes(const QString &path, const QByteArray &bytes)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly | QIODevice::Truncate) && f.write(bytes) == bytes.size();
}

QByteArray levoyHeader(int nx, int ny, int nz, std::int32_t mapLength, bool bigEndian)
{
    QByteArray h;
    auto s16 = [&](int v) { appendValue<qint16>(h, qint16(v), bigEndian); };
    s16(1); // map_version
    for (int group = 0; group < 6; ++group) { // orig_min/max/len, extr_min/max/len: historical
        s16(0);
        s16(0);
        s16(0);
    }
    s16(0), s16(0), s16(0); // map_min
    s16(nx - 1), s16(ny - 1), s16(nz - 1); // map_max
    s16(nx), s16(ny), s16(nz); // map_len
    s16(0); // map_warps
    appendValue<qint32>(h, mapLength, bigEndian);
    Q_ASSERT(h.size() == 62);
    return h;
}

} // namespace palpate::test
