// SPDX-License-Identifier: MIT
#pragma once

#include "common/iofixtures.h" // readFileBytes

#include <QByteArray>
#include <QString>

namespace palpate::test {

// Real file-system faults for the save tests (tests/integration/tst_savefault.cpp, tests/gui/tst_screenshotfault.cpp).
// Root ignores permission bits, so as root a fault is a real mount; without root a full disk cannot be made.
bool runningAsRoot();

// A tmpfs mounted over `dir` for one test (root only); unmounted when it goes out of scope.
class TinyTmpfs
{
public:
    TinyTmpfs(const QString &dir, const char *options);
    ~TinyTmpfs();
    TinyTmpfs(const TinyTmpfs &) = delete;
    TinyTmpfs &operator=(const TinyTmpfs &) = delete;

    bool mounted() const { return m_mounted; }
    QString error() const { return m_error; } // why the mount failed, in words
    bool remountReadOnly();

private:
    QByteArray m_dir;
    bool m_mounted = false;
    QString m_error;
};

// Writes into dir/filler until the file system refuses another byte.
bool fillUp(const QString &dir);

} // namespace palpate::test
