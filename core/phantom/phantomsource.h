// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadresult.h"

namespace palpate {

// Sources "phantom:NAME[:N]" with NAME shepp-logan (default N 256), shell (128) or orbital (128).
bool isPhantomSourceName(const QString &source); // starts with "phantom:"
LoadResult loadPhantom(const QString &source);
QStringList phantomNames();

} // namespace palpate
