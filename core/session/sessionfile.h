// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationstate.h"
#include "core/session/session.h"

#include <QString>

#include <optional>

namespace palpate {

// A session on disk: the `.palpate` JSON and, beside it, the deformation state file (NRRD, through
// DeformationStateFile). Paths in the file are relative to the session's folder, so a folder holding a session,
// its volume and its deformation can be moved or shared as a whole.
class SessionFile
{
public:
    // "<dir>/<name>.palpate" → "<dir>/<name>.deformation.nrrd"
    static QString deformationPathFor(const QString &sessionPath);

    // Writes the deformation state (when given) and then the session, both through QSaveFile. `session` holds
    // absolute paths (or a "phantom:" source); they are written relative to the session's folder.
    // False with the path and reason in *error; a failed save leaves any earlier files whole: the session is
    // written and flushed to its temporary file before the state file is replaced, so only a failure of the final
    // rename could leave a new state file beside the old session (tests/integration/tst_savefault.cpp).
    static bool save(const QString &path, const Session &session, const DeformationState *deformation, QString *error);

    // Reads a session and resolves its paths against the session's folder (absolute in the result).
    // nullopt with the path and reason in *error.
    static std::optional<Session> load(const QString &path, QString *error);

    static QString relativePath(const QString &sessionPath, const QString &target);
    static QString resolvePath(const QString &sessionPath, const QString &stored);
};

} // namespace palpate
