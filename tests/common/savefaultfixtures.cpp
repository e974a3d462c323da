// SPDX-License-Identifier: MIT
#include "common/savefaultfixtures.h"

#include <QDir>
#include <QFile>

#include <sys/mount.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace palpate::test {

bool runningAsRoot()
{
    return ::geteuid() == 0;
}

TinyTmpfs::TinyTmpfs(const QString &dir, const char *options) : m_dir(QFile::encodeName(dir))
{
    if (::mount("tmpfs", m_dir.constData(), "tmpfs", 0, options) == 0)
        m_mounted = true;
    else
        m_error = QString::fromLocal8Bit(std::strerror(errno));
}

TinyTmpfs::~TinyTmpfs()
{
    if (m_mounted)
        ::umount2(m_dir.constData(), MNT_DETACH);
}

bool TinyTmpfs::remountReadOnly()
{
    return ::mount("tmpfs", m_dir.constData(), "tmpfs", MS_REMOUNT | MS_RDONLY, nullptr) == 0;
}

bool fillUp(const QString &dir)
{
    QFile filler(QDir(dir).filePath(QStringLiteral("filler")));
    if (!filler.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return false;
    const QByteArray page(4096, 'x');
    while (filler.write(page) == page.size()) { }
    while (filler.write("x", 1) == 1) { }
    return true;
}

} // namespace palpate::test
