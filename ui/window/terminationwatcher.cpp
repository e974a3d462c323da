// SPDX-License-Identifier: MIT
#include "ui/window/terminationwatcher.h"

#include "ui/window/recoverycontroller.h"

#include <QCoreApplication>
#include <QLoggingCategory>
#include <QSocketNotifier>
#include <QTimer>

#ifdef Q_OS_UNIX
#include <csignal>
#include <sys/socket.h>
#include <unistd.h>
#endif

namespace palpate {

Q_LOGGING_CATEGORY(lcTermination, "palpate.termination")

namespace {

#ifdef Q_OS_UNIX
int g_fds[2] = { -1, -1 }; // [0] written by the handler, [1] read by the notifier
constexpr int kSignals[] = { SIGTERM, SIGHUP, SIGINT };

extern "C" void onTerminationSignal(int signal)
{
    const unsigned char byte = static_cast<unsigned char>(signal);
    [[maybe_unused]] const ssize_t written = ::write(g_fds[0], &byte, 1);
}
#endif

} // namespace

TerminationWatcher::TerminationWatcher(QObject *parent) : QObject(parent)
{
    setObjectName(QStringLiteral("terminationWatcher"));
#ifdef Q_OS_UNIX
    if (g_fds[0] >= 0 || ::socketpair(AF_UNIX, SOCK_STREAM, 0, g_fds) != 0) {
        qCWarning(lcTermination) << "no termination handler: a socket pair is already in use or cannot be made";
        return;
    }
    m_notifier = new QSocketNotifier(g_fds[1], QSocketNotifier::Read, this);
    connect(m_notifier, &QSocketNotifier::activated, this, &TerminationWatcher::readSignal);
    struct sigaction action = {};
    action.sa_handler = onTerminationSignal;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    for (int s : kSignals)
        ::sigaction(s, &action, nullptr);
#endif
}

TerminationWatcher::~TerminationWatcher()
{
#ifdef Q_OS_UNIX
    if (!m_notifier)
        return;
    for (int s : kSignals)
        std::signal(s, SIG_DFL);
    delete m_notifier;
    ::close(g_fds[0]);
    ::close(g_fds[1]);
    g_fds[0] = g_fds[1] = -1;
#endif
}

void TerminationWatcher::readSignal()
{
#ifdef Q_OS_UNIX
    unsigned char byte = 0;
    if (::read(g_fds[1], &byte, 1) == 1) {
        m_received = int(byte);
        Q_EMIT terminationRequested(int(byte));
    }
#endif
}

TerminationWatcher *watchTermination(QObject *parent)
{
    auto *watcher = new TerminationWatcher(parent);
    // Until the recovery is set up, a signal only ends the event loop that runs (a restore prompt's, say); the
    // recovery's own handler then sees received() and quits.
    QObject::connect(watcher, &TerminationWatcher::terminationRequested, watcher, [] { QCoreApplication::exit(0); });
    return watcher;
}

void quitCleanlyOnTermination(TerminationWatcher *watcher, RecoveryController *recovery)
{
    QObject::disconnect(watcher, &TerminationWatcher::terminationRequested, nullptr, nullptr);
    auto quit = [recovery](int signal) {
        qCInfo(lcTermination) << "signal" << signal << "received: the work is kept for the next start";
        recovery->keepForNextStart();
        QCoreApplication::exit(0); // every event loop, a modal dialog's too
    };
    QObject::connect(watcher, &TerminationWatcher::terminationRequested, recovery, quit);
    if (const int early = watcher->received())
        QTimer::singleShot(0, recovery, [quit, early] { quit(early); }); // once the event loop runs
}

} // namespace palpate
