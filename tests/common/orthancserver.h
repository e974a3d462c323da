// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsserver.h"

#include <QProcess>
#include <QStringList>
#include <QTemporaryDir>

#include <memory>

namespace palpate::test {

// A real DICOM server for the PACS tests: Debian's Orthanc (/usr/sbin/Orthanc), started on free loopback ports with
// a generated configuration (its own storage in a temporary folder, HTTP without authentication and loopback only,
// every DICOM service allowed, Palpate's storage SCP registered as the C-MOVE destination), stopped by the
// destructor. The tests fill it by C-STORE with DCMTK's storescu.
class OrthancServer
{
public:
    struct Options
    {
        bool checkCalledAet = false; // Orthanc's DicomCheckCalledAet: refuse associations not called ORTHANCTEST
    };

    static constexpr const char *kAeTitle = "ORTHANCTEST";
    static constexpr const char *kMoveAeTitle = "PALPATEMOVE"; // the C-MOVE destination Orthanc knows

    OrthancServer();
    explicit OrthancServer(const Options &options);
    ~OrthancServer();

    // Empty when the tool is installed; otherwise what is missing (a test skips on it).
    static QString missingTools();
    // A TCP port nothing listens on at this moment (bound to port 0 and released).
    static int freePort();

    // Starts Orthanc and waits until it answers C-ECHO (up to 30 s). Empty on success, else why (with its log).
    QString start();
    void kill(); // SIGKILL, as a crash or a pulled cable would: callable from any thread
    bool running() const;

    // Sends files and folders (recursively) by C-STORE with storescu; empty on success, else its output.
    QString store(const QStringList &paths) const;

    int dicomPort() const { return m_dicomPort; }
    int movePort() const { return m_movePort; }
    PacsServer server(PacsServer::RetrieveMethod method = PacsServer::RetrieveMethod::Get) const;
    QString log() const;

private:
    Options m_options;
    QTemporaryDir m_dir;
    std::unique_ptr<QProcess> m_process;
    qint64 m_pid = 0;
    int m_dicomPort = 0;
    int m_httpPort = 0;
    int m_movePort = 0;
};

} // namespace palpate::test
