// SPDX-License-Identifier: MIT
#include "core/pacs/pacsserver.h"

namespace palpate {

bool PacsServer::isValidAeTitle(const QString &aeTitle)
{
    if (aeTitle.isEmpty() || aeTitle.size() > 16 || aeTitle.trimmed().isEmpty())
        return false;
    for (QChar c : aeTitle) {
        if (c.unicode() < 0x20 || c.unicode() > 0x7e || c == u'\\')
            return false;
    }
    return true;
}

std::optional<PacsServer> PacsServer::fromAddress(const QString &address, QString *error)
{
    auto fail = [error, &address](const QString &why) -> std::optional<PacsServer> {
        if (error)
            *error = QStringLiteral("\"%1\" is not AET@HOST:PORT: %2").arg(address, why);
        return std::nullopt;
    };
    const qsizetype at = address.indexOf(u'@');
    const qsizetype colon = address.lastIndexOf(u':');
    if (at <= 0 || colon < at + 2)
        return fail(QStringLiteral("expected an AE title, '@', a host, ':' and a port"));
    PacsServer s;
    s.calledAeTitle = address.left(at);
    s.host = address.mid(at + 1, colon - at - 1);
    bool ok = false;
    s.port = address.mid(colon + 1).toInt(&ok);
    if (!isValidAeTitle(s.calledAeTitle))
        return fail(QStringLiteral("the AE title must be 1 to 16 printable ASCII characters"));
    if (!ok || s.port < 1 || s.port > 65535)
        return fail(QStringLiteral("the port must be a number from 1 to 65535"));
    return s;
}

QString PacsServer::address() const
{
    return QStringLiteral("%1@%2:%3").arg(calledAeTitle, host).arg(port);
}

QString PacsServer::validationError() const
{
    if (!isValidAeTitle(calledAeTitle))
        return QStringLiteral("the called AE title must be 1 to 16 printable ASCII characters");
    if (!isValidAeTitle(callingAeTitle))
        return QStringLiteral("the calling AE title must be 1 to 16 printable ASCII characters");
    if (host.trimmed().isEmpty())
        return QStringLiteral("the host is empty");
    if (port < 1 || port > 65535)
        return QStringLiteral("the port must be from 1 to 65535");
    if (retrieveMethod == RetrieveMethod::Move) {
        if (!isValidAeTitle(moveAeTitle))
            return QStringLiteral("the storage AE title for C-MOVE must be 1 to 16 printable ASCII characters");
        if (movePort < 1 || movePort > 65535)
            return QStringLiteral("the storage port for C-MOVE must be from 1 to 65535");
    }
    return {};
}

} // namespace palpate
