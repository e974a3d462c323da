// SPDX-License-Identifier: MIT
#include "core/pacs/pacsstatus.h"

namespace palpate::PacsStatus {

bool isPending(std::uint16_t status)
{
    return status == 0xFF00 || status == 0xFF01;
}

QString text(std::uint16_t status)
{
    QString what;
    if (status == kSuccess)
        what = QStringLiteral("success");
    else if (isPending(status))
        what = QStringLiteral("pending");
    else if (status == kCancel)
        what = QStringLiteral("cancelled");
    else if (status == 0xA700 || status == 0xA701 || status == 0xA702)
        what = QStringLiteral("refused: out of resources");
    else if (status == 0xA801)
        what
            = QStringLiteral("refused: move destination unknown (the server does not know Palpate's storage AE title)");
    else if (status == 0xA900)
        what = QStringLiteral("identifier does not match the SOP class");
    else if (status == 0x0122)
        what = QStringLiteral("SOP class not supported");
    else if (status == 0x0124)
        what = QStringLiteral("refused: not authorized");
    else if (status == 0x0211)
        what = QStringLiteral("unrecognized operation");
    else if (status == 0x0110)
        what = QStringLiteral("processing failure");
    else if (status == kSubOperationsWithFailures)
        what = QStringLiteral("warning: one or more sub-operations failed");
    else if ((status & 0xF000) == 0xC000)
        what = QStringLiteral("failed: unable to process");
    else if ((status & 0xF000) == 0xA000)
        what = QStringLiteral("failed");
    else
        what = QStringLiteral("unknown status");
    return QStringLiteral("0x%1 (%2)").arg(status, 4, 16, QLatin1Char('0')).arg(what);
}

} // namespace palpate::PacsStatus
