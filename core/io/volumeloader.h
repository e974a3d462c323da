// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"

namespace palpate {

// The one entry point every caller (File ▸ Open, `palpate FILE`, --info, --convert, sessions, fuzzers)
// uses to turn a path into a volume. It picks the reader from the file's content and name.
LoadResult loadVolume(const QString &path, const LoadOptions &options = {});

// "phantom:shepp-logan[:N]", "phantom:shell[:N]", "phantom:orbital[:N]" name the built-in volumes.
bool isPhantomSource(const QString &source);

} // namespace palpate
