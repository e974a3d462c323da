// SPDX-License-Identifier: MIT
#include "common/orthancserver.h"

#include "core/pacs/pacsclient.h"

#include <QDeadlineTimer>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QStandardPaths>
#include <QThread>

#include <arpa/inet.h>
#include <csignal>
#include <netinet/in.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <unistd.h>

namespace palpate::test {

namespace {

const QString kOrthanc = QStringLiteral("/usr/sbin/Orthanc");

} // namespace

OrthancServer::OrthancServer() : OrthancServer(Options {}) { }

OrthancServer::OrthancServer(const Options &options) : m_options(options) { }

OrthancServer::~OrthancServer()
{
    if (m_process && m_process->state() != QProcess::NotRunning) {
        m_process->terminate();
        if (!m_process->waitForFinished(10000)) {
            m_process->kill();
            m_process->waitForFinished(5000);
        }
    }
}

QString OrthancServer::missingTools()
{
    if (!QFileInfo(kOrthanc).isExecutable())
        return QStringLiteral("Orthanc is not installed (Debian package orthanc, %1)").arg(kOrthanc);
    if (QStandardPaths::findExecutable(QStringLiteral("storescu")).isEmpty())
        return QStringLiteral("DCMTK's storescu is not installed (Debian package dcmtk)");
    return {};
}

int OrthancServer::freePort()
{
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    if (fd < 0)
        return 0;
    sockaddr_in addr {};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    addr.sin_port = 0;
    socklen_t len = sizeof addr;
    int port = 0;
    if (::bind(fd, reinterpret_cast<sockaddr *>(&addr), sizeof addr) == 0
        && ::getsockname(fd, reinterpret_cast<sockaddr *>(&addr), &len) == 0)
        port = ntohs(addr.sin_port);
    ::close(fd);
    return port;
}

PacsServer OrthancServer::server(PacsServer::RetrieveMethod method) const
{
    PacsServer s;
    s.name = QStringLiteral("Orthanc (test)");
    s.calledAeTitle = QString::fromLatin1(kAeTitle);
    s.host = QStringLiteral("127.0.0.1");
    s.port = m_dicomPort;
    s.retrieveMethod = method;
    s.moveAeTitle = QString::fromLatin1(kMoveAeTitle);
    s.movePort = m_movePort;
    return s;
}

QString OrthancServer::start()
{
    if (!m_dir.isValid())
        return QStringLiteral("no temporary folder");
    m_dicomPort = freePort();
    m_httpPort = freePort();
    m_movePort = freePort();
    while (m_httpPort == m_dicomPort)
        m_httpPort = freePort();
    while (m_movePort == m_dicomPort || m_movePort == m_httpPort)
        m_movePort = freePort();
    if (m_dicomPort == 0 || m_httpPort == 0 || m_movePort == 0)
        return QStringLiteral("no free loopback port");
    const QString storage = m_dir.filePath(QStringLiteral("storage"));
    QDir().mkpath(storage);
    const QJsonObject config {
        { QStringLiteral("Name"), QStringLiteral("PalpateTest") },
        { QStringLiteral("StorageDirectory"), storage },
        { QStringLiteral("IndexDirectory"), storage },
        { QStringLiteral("DicomAet"), QString::fromLatin1(kAeTitle) },
        { QStringLiteral("DicomPort"), m_dicomPort },
        { QStringLiteral("HttpPort"), m_httpPort },
        { QStringLiteral("RemoteAccessAllowed"), false },
        { QStringLiteral("AuthenticationEnabled"), false },
        { QStringLiteral("DicomCheckCalledAet"), m_options.checkCalledAet },
        { QStringLiteral("DicomAlwaysAllowEcho"), true },
        { QStringLiteral("DicomAlwaysAllowStore"), true },
        { QStringLiteral("DicomAlwaysAllowFind"), true },
        { QStringLiteral("DicomAlwaysAllowGet"), true },
        { QStringLiteral("DicomAlwaysAllowMove"), true },
        { QStringLiteral("DicomCheckModalityHost"), false },
        { QStringLiteral("DicomModalities"),
            QJsonObject { { QStringLiteral("palpate"),
                QJsonArray { QString::fromLatin1(kMoveAeTitle), QStringLiteral("127.0.0.1"), m_movePort } } } },
        { QStringLiteral("Plugins"), QJsonArray {} },
        { QStringLiteral("ConcurrentJobs"), 1 },
    };
    const QString configPath = m_dir.filePath(QStringLiteral("orthanc.json"));
    QFile f(configPath);
    if (!f.open(QIODevice::WriteOnly) || f.write(QJsonDocument(config).toJson()) < 0)
        return QStringLiteral("cannot write %1").arg(configPath);
    f.close();

    m_process = std::make_unique<QProcess>();
    m_process->setProcessChannelMode(QProcess::MergedChannels);
    m_process->setStandardOutputFile(m_dir.filePath(QStringLiteral("orthanc.log")));
    m_process->setWorkingDirectory(m_dir.path());
    // A test that crashes must not leave its Orthanc running: the kernel kills it with its parent.
    m_process->setChildProcessModifier([] { ::prctl(PR_SET_PDEATHSIG, SIGKILL); });
    m_process->start(kOrthanc, { configPath });
    if (!m_process->waitForStarted(10000))
        return QStringLiteral("%1 did not start: %2").arg(kOrthanc, m_process->errorString());
    m_pid = m_process->processId();

    const QDeadlineTimer deadline(30000);
    QString lastError;
    while (!deadline.hasExpired()) {
        if (m_process->state() == QProcess::NotRunning)
            return QStringLiteral("Orthanc exited at start-up:\n%1").arg(log());
        lastError = PacsClient(server()).echo();
        if (lastError.isEmpty())
            return {};
        QThread::msleep(100);
    }
    return QStringLiteral("Orthanc did not answer C-ECHO within 30 s (%1):\n%2").arg(lastError, log());
}

void OrthancServer::kill()
{
    if (m_pid > 0)
        ::kill(pid_t(m_pid), SIGKILL);
}

bool OrthancServer::running() const
{
    return m_process && m_process->state() != QProcess::NotRunning;
}

QString OrthancServer::store(const QStringList &paths) const
{
    QProcess p;
    p.setProcessChannelMode(QProcess::MergedChannels);
    QStringList args { QStringLiteral("-aet"), QStringLiteral("TESTSTORESCU"), QStringLiteral("-aec"),
        QString::fromLatin1(kAeTitle), QStringLiteral("--required"), QStringLiteral("+sd"), QStringLiteral("+r"),
        QStringLiteral("127.0.0.1"), QString::number(m_dicomPort) };
    args += paths;
    p.start(QStandardPaths::findExecutable(QStringLiteral("storescu")), args);
    if (!p.waitForFinished(120000))
        return QStringLiteral("storescu did not finish within 120 s");
    if (p.exitStatus() != QProcess::NormalExit || p.exitCode() != 0)
        return QStringLiteral("storescu failed (exit %1):\n%2")
            .arg(p.exitCode())
            .arg(QString::fromLocal8Bit(p.readAll()));
    return {};
}

QString OrthancServer::log() const
{
    QFile f(m_dir.filePath(QStringLiteral("orthanc.log")));
    if (!f.open(QIODevice::ReadOnly))
        return {};
    const QByteArray all = f.readAll();
    return QString::fromLocal8Bit(all.right(4000));
}

} // namespace palpate::test
