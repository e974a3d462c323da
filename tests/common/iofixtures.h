// SPDX-License-Identifier: MIT
#pragma once

#include <QByteArray>
#include <QString>
#include <QtEndian>

#include <cstdint>
#include <initializer_list>

namespace palpate::test {

// Writes `bytes` to dir/name and returns the path; QFAIL-free so it can be used in helpers: an empty return
// means the write failed.
QString writeTestFile(const QString &dir, const QString &name, const QByteArray &bytes);
// The whole file, or empty when it cannot be read; and a whole-file write that says whether every byte went out.
QByteArray readFileBytes(const QString &path);
bool writeFileBytes(const QString &path, const QByteArray &bytes);

// Appends values in the given byte order, for building headers and voxel blocks byte by byte.
template<typename T> void appendValue(QByteArray &out, T value, bool bigEndian = false)
{
    char buf[sizeof(T)];
    if (bigEndian)
        qToBigEndian(value, buf);
    else
        qToLittleEndian(value, buf);
    out.append(buf, sizeof(T));
}

// The 62-byte Levoy/VolPack header (formats.md §1a) with the given lengths and map_length.
QByteArray levoyHeader(int nx, int ny, int nz, std::int32_t mapLength, bool bigEndian);

} // namespace palpate::test
