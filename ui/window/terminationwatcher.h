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

Q_SIGNALS:
    void terminationRequested(int signal);

private:
    void readSignal();

    QSocketNotifier *m_notifier = nullptr;
};

// How the app ends on such a signal: as a quit does (the event loop returns, every destructor runs, the lock goes),
// but without the unsaved-changes question no one is there to answer — so the recovery controller keeps this
// session's work for the next start to offer instead of removing it.
void quitCleanlyOnTermination(RecoveryController *recovery);

} // namespace palpate
