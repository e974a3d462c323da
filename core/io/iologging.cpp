// SPDX-License-Identifier: MIT
#include "core/io/iologging.h"

namespace palpate {

Q_LOGGING_CATEGORY(lcIo, "palpate.io", QtInfoMsg)

} // namespace palpate
