// SPDX-License-Identifier: MIT
#pragma once

#include <QStringList>

#include <vector>

namespace palpate {

// Which objects Palpate takes in when it acts as a storage SCP (C-GET's sub-operations on the query's association,
// or its own SCP for C-MOVE), and in which transfer syntaxes: those the DICOM reader decodes (no JPEG 2000).
namespace PacsStorageSopClasses {

// The image storage classes a volume can come from. An association holds at most 128 presentation contexts, so
// C-GET offers these rather than every storage class DCMTK knows.
const std::vector<const char *> &forGet();
// For the C-MOVE SCP: those of forGet(), then as many more of the storage classes DCMTK knows as fit beside
// Verification in DCMTK's limit of 128 presentation contexts per SCP profile.
std::vector<const char *> forMove();

QStringList uncompressedTransferSyntaxes();
QStringList acceptedTransferSyntaxes(); // uncompressed first, then deflate, RLE, JPEG, JPEG-LS

} // namespace PacsStorageSopClasses

} // namespace palpate
