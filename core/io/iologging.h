// SPDX-License-Identifier: MIT
#pragma once

#include <QLoggingCategory>

namespace palpate {

Q_DECLARE_LOGGING_CATEGORY(lcIo) // "palpate.io": what the readers decided and why

} // namespace palpate
