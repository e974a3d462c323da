// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"

#include <QString>

#include <optional>

namespace palpate {

// Text forms of RawParameters, shared by `palpate --raw-*`, palpate-bench and the import dialog so they all
// accept the same spellings.
std::optional<glm::ivec3> parseRawDims(const QString &text); // "256x256x225", "256,256,225", "256 256 225"
std::optional<glm::dvec3> parseRawSpacing(const QString &text); // "0.5" (isotropic) or three numbers as above
std::optional<bool> parseRawBigEndian(const QString &text); // little|le|big|be → false/true
std::optional<std::int64_t> parseRawSkip(const QString &text); // non-negative byte count

// Sets one field of `p` from a command-line style key ("dims", "type", "endian", "skip", "spacing").
// Returns false with *error naming the key and the bad value.
bool setRawParameter(RawParameters &p, const QString &key, const QString &value, QString *error);

} // namespace palpate
