// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsserver.h"

#include <QFutureWatcher>
#include <QWidget>

class QComboBox;
class QLabel;
class QLineEdit;
class QListWidget;
class QPushButton;
class QSpinBox;

namespace palpate {

// Preferences ▸ DICOM servers: the list of servers (name, called AE title, host, port, calling AE title, retrieve
// by C-GET or C-MOVE and, for C-MOVE, the AE title and port of Palpate's storage SCP) and a Test button that sends
// C-ECHO on a worker thread and says what happened within a few seconds.
class PacsServersPage : public QWidget
{
    Q_OBJECT
public:
    explicit PacsServersPage(const QList<PacsServer> &servers, QWidget *parent = nullptr);
    ~PacsServersPage() override;

    QList<PacsServer> servers() const;
    // Empty when every entry can be used; otherwise the first problem, naming the server.
    QString validationError() const;

public Q_SLOTS:
    void addServer();
    void removeServer();
    void testServer();

private:
    void showServer(int row);
    void storeEdits();
    void updateMoveFields();

    QList<PacsServer> m_servers;
    int m_shown = -1;
    QListWidget *m_list;
    QLineEdit *m_name;
    QLineEdit *m_calledAet;
    QLineEdit *m_host;
    QSpinBox *m_port;
    QLineEdit *m_callingAet;
    QComboBox *m_method;
    QLineEdit *m_moveAet;
    QSpinBox *m_movePort;
    QPushButton *m_add;
    QPushButton *m_remove;
    QPushButton *m_test;
    QLabel *m_testResult;
    QFutureWatcher<QString> m_echo;
};

} // namespace palpate
