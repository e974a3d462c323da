// SPDX-License-Identifier: MIT
#include "fuzzinput.h"

#include <QDir>
#include <QFile>
#include <QLoggingCategory>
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

void quietLogging()
{
    static const bool once = [] {
        QLoggingCategory::setFilterRules(
            QStringLiteral("*.debug=false\n*.info=false\n*.warning=false\n*.critical=false"));
        if (qEnvironmentVariableIsEmpty("PALPATE_MAX_VOLUME_MB"))
            qputenv("PALPATE_MAX_VOLUME_MB", "512");
        return true;
    }();
    (void)once;
}

} // namespace palpate::fuzz
