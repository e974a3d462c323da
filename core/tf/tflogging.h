// SPDX-License-Identifier: MIT
#pragma once

#include <QLoggingCategory>

namespace palpate {
Q_DECLARE_LOGGING_CATEGORY(lcTransferFunction)
} // namespace palpate
