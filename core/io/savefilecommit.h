// SPDX-License-Identifier: MIT
#pragma once

class QSaveFile;

namespace palpate {

// Use instead of QSaveFile::commit(). Qt 6.4's commit() closes the device, and a failing flush of the write
// buffer inside close() is dropped: on a full disk a small file (everything fits the 16 KiB buffer, so every
// write() "succeeded") was committed EMPTY over the old one (found by tests/integration/tst_savefault.cpp).
// This flushes first and does not commit when that fails; on false, file.errorString() says why
// ("No space left on device") and the old file is untouched.
bool commitSaveFile(QSaveFile &file);

} // namespace palpate
