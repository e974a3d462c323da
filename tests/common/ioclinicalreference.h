// SPDX-License-Identifier: MIT
#pragma once

#include <QJsonDocument>
#include <QString>
#include <QStringList>

namespace palpate::test {

// Debian's python3-pydicom test files and mricron-data templates, which the clinical-format tests use.
QString pydicomTestFiles(); // /usr/lib/python3/dist-packages/pydicom/data/test_files
QString mricronTemplates(); // /usr/share/mricron/templates

// What a run of an outside reference tool gave. Absent: the tool is not installed (no /usr/bin/python3, or the
// script's import of a module raised ModuleNotFoundError) — the test that needs it skips. Failed: the tool is
// there and did not do its job (non-zero exit, a crash, a time-out, no JSON) — the test that needs it fails,
// since that is what these tests exist to catch.
struct ReferenceRun
{
    enum class Outcome { Ok, Absent, Failed };
    Outcome outcome = Outcome::Failed;
    QJsonDocument json;
    QString why; // empty when Ok

    bool ok() const { return outcome == Outcome::Ok; }
    bool absent() const { return outcome == Outcome::Absent; }
};

// Runs Debian's /usr/bin/python3 on a script (a path; tests pass PALPATE_SOURCE_DIR "/tests/integration/scripts/...")
// and parses its JSON stdout.
ReferenceRun runPythonReference(const QString &script, const QStringList &args);
// The same with the program given as text (python3 -c CODE ARGS...).
ReferenceRun runPythonCode(const QString &code, const QStringList &args);

} // namespace palpate::test

// In a test function: skips it when the tool is absent, fails it when the tool ran and failed.
#define PALPATE_REQUIRE_REFERENCE(run)                                                                                 \
    do {                                                                                                               \
        if ((run).absent())                                                                                            \
            QSKIP(qPrintable((run).why));                                                                              \
        QVERIFY2((run).ok(), qPrintable((run).why));                                                                   \
    } while (false)
