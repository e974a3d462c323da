// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationstate.h"
#include "core/io/loadoptions.h"
#include "core/tf/transferfunction.h"

#include <QByteArray>
#include <QString>

#include <optional>

namespace palpate {

// What crash recovery keeps of the user's work: where the volume came from and how it was loaded (so it can be
// loaded again: the voxels themselves are not copied), the transfer function, and the whole deformation.
struct RecoverySnapshot
{
    static constexpr auto kFormat = "palpate-recovery";
    static constexpr int kVersion = 1;

    QString source; // path or phantom:NAME, as given to loadVolume
    LoadOptions loadOptions; // RAW parameters and DICOM series (progress is not kept)
    TransferFunction transferFunction;
    DeformationState deformation;

    // The JSON index of a snapshot; the deformation itself lives in the state file named `stateFileName`
    // beside it (DeformationStateFile: small, gzip NRRD, CRC-checked).
    QByteArray toJson(const QString &stateFileName) const;
    // Parses the index; *stateFileName receives the name of the state file. Returns nothing with *error set when
    // the bytes are not a snapshot this build reads.
    static std::optional<RecoverySnapshot> fromJson(const QByteArray &json, QString *stateFileName, QString *error);
};

} // namespace palpate
