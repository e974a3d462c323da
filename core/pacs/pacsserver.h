// SPDX-License-Identifier: MIT
#pragma once

#include <QString>

#include <optional>

namespace palpate {

// One DICOM server as the user configured it (Preferences ▸ DICOM servers) or named it on the command line
// (AET@HOST:PORT). C-MOVE needs Palpate's own storage SCP, which the server must know as moveAeTitle at this
// machine's address and movePort; C-GET brings the instances back on the query's own association.
struct PacsServer
{
    enum class RetrieveMethod { Get, Move };

    static constexpr const char *kDefaultCallingAeTitle = "PALPATE";

    QString name;
    QString calledAeTitle;
    QString host;
    int port = 104;
    QString callingAeTitle = QString::fromLatin1(kDefaultCallingAeTitle);
    RetrieveMethod retrieveMethod = RetrieveMethod::Get;
    QString moveAeTitle = QString::fromLatin1(kDefaultCallingAeTitle);
    int movePort = 11112;

    // "AET@HOST:PORT"; *error says what is wrong when it does not parse.
    static std::optional<PacsServer> fromAddress(const QString &address, QString *error = nullptr);
    QString address() const; // AET@HOST:PORT
    QString displayName() const { return name.isEmpty() ? address() : name; }

    // An AE title is 1-16 characters of printable ASCII without backslash, not all spaces (PS3.5 AE VR).
    static bool isValidAeTitle(const QString &aeTitle);
    // Empty when the entry can be used; otherwise what is missing or wrong, in words.
    QString validationError() const;

    bool operator==(const PacsServer &) const = default;
};

} // namespace palpate
