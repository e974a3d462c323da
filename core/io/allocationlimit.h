// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <cstdint>

namespace palpate {

// The most bytes one volume-sized buffer may take. Readers and Volume::create check a header's size against it
// before allocating, so a file that claims more voxels than the machine can hold is refused with a message
// instead of being met by the kernel's OOM killer (Linux overcommits: a huge malloc succeeds and the process
// dies later, on first touch). The limit is PALPATE_MAX_VOLUME_MB (MiB) when set, else three quarters of the
// physical memory (or of a cgroup v2 memory.max, if lower).
std::int64_t volumeByteLimit();

// Empty when `bytes` fits volumeByteLimit(); otherwise a sentence naming `what`, the size and the limit.
QString checkVolumeAllocation(std::int64_t bytes, const QString &what = QStringLiteral("the volume"));

// Compressed streams (gzip/zlib deflate) expand at most ~1032:1; a header that asks for more decompressed bytes
// than its compressed payload can hold is lying, and is refused before anything is allocated.
constexpr std::int64_t kMaxDeflateRatio = 1032;
bool deflateCanHold(std::int64_t compressedBytes, std::int64_t decompressedBytes);

} // namespace palpate
