// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

class QSocketNotifier;

namespace palpate {

class RecoveryController;

// Turns SIGTERM, SIGHUP and SIGINT (a desktop logout, a closed terminal, Ctrl+C) into a Qt signal on the GUI
// thread. The handler only writes the signal's number into a socket pair (the classic self-pipe: nothing else is
// safe in a signal handler); a QSocketNotifier reads it in the event loop. One per process; the destructor puts
// the default handlers back.
class TerminationWatcher : public QObject
{
    Q_OBJECT
public:
    explicit TerminationWatcher(QObject *parent = nullptr);
    ~TerminationWatcher() override;

    bool isActive() const { return m_notifier != nullptr; }
    // The last signal received (0: none yet), so one that came before anyone listened is not lost.
    int received() const { return m_received; }

Q_SIGNALS:
    void terminationRequested(int signal);

private:
    void readSignal();

    QSocketNotifier *m_notifier = nullptr;
    int m_received = 0;
};

// How the app ends on such a signal: as a quit does (the event loop returns, every destructor runs, the lock goes),
// but without the unsaved-changes question no one is there to answer — so the recovery controller keeps this
// session's work for the next start to offer instead of removing it. `watcher` is made before the recovery takes its
// lock (watchTermination), so no signal in between meets the default action, which would leave the lock behind; one
// that came meanwhile is handled as soon as the event loop runs.
TerminationWatcher *watchTermination(QObject *parent);
void quitCleanlyOnTermination(TerminationWatcher *watcher, RecoveryController *recovery);

} // namespace palpate
