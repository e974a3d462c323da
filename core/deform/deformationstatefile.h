// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationstate.h"

#include <QString>

#include <optional>

namespace palpate {

class DeformationEngine;

// The native deformation state file (DESIGN.md, "Files written by Palpate"): a gzip NRRD of the forward field,
// type float, sizes 3 nx ny nz, kinds vector domain domain domain, space left-posterior-superior, space
// origin/directions placing node (0,0,0) at the volume box corner and stepping by the node spacing along the
// volume axes,. The vectors are stored along the volume axes, exactly as the engine holds them;
// the measurement frame (the volume's direction matrix) turns them into LPS. Key/value fields carry the
// volume's own grid, the ChainMail parameters, the stroke log and a CRC-32 of the field bytes.
class DeformationStateFile
{
public:
    static constexpr const char *formatKey = "palpate_deformation_state";
    static constexpr int formatVersion = 1;

    // Saves through QSaveFile. Returns false with the path and reason in *error.
    static bool save(const QString &path, const DeformationState &state, QString *error);

    // Reads a state; nullopt with the path and reason in *error when the file is not one, is truncated or
    // corrupt (CRC), or holds values out of range. Nothing is changed on failure: callers load into a
    // temporary and swap it in (DeformationEngine::setState) only when it fits their volume.
    static std::optional<DeformationState> load(const QString &path, QString *error);

    // load() into a temporary, then DeformationEngine::setState: on any failure the engine keeps its current
    // deformation and *error says why (including "made for another volume").
    static bool loadInto(DeformationEngine &engine, const QString &path, QString *error);
};

} // namespace palpate
