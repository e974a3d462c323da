// SPDX-License-Identifier: MIT
#pragma once

#include <QJsonDocument>
#include <QString>
#include <QStringList>

namespace palpate::test {

// Debian's python3-pydicom test files and mricron-data templates, which the clinical-format tests use.
QString pydicomTestFiles(); // /usr/lib/python3/dist-packages/pydicom/data/test_files
QString mricronTemplates(); // /usr/share/mricron/templates

// Runs Debian's /usr/bin/python3 on a script (a path; tests pass PALPATE_SOURCE_DIR "/tests/integration/scripts/...")
// and parses its JSON stdout.
// Returns a null document with *why set when python or its modules are missing or the script fails.
QJsonDocument runPythonReference(const QString &script, const QStringList &args, QString *why);

} // namespace palpate::test
