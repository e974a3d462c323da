// SPDX-License-Identifier: MIT
#include "fuzzinput.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>

namespace palpate::fuzz {

QString writeInput(const std::uint8_t *data, std::size_t size, const char *fileNameSuffix)
{
    static QTemporaryDir dir(QDir::tempPath() + QStringLiteral("/palpate-fuzz-XXXXXX"));
    const QString path = dir.filePath(QStringLiteral("input") + QString::fromUtf8(fileNameSuffix));
    QFile f(path);
    if (f.open(QIODevice::WriteOnly | QIODevice::Truncate))
        f.write(reinterpret_cast<const char *>(data), qint64(size));
    return path;
}

} // namespace palpate::fuzz
