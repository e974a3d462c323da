// SPDX-License-Identifier: MIT
#include "ui/pacs/pacsserverspage.h"

#include "core/pacs/pacsclient.h"

#include <QComboBox>
#include <QElapsedTimer>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QListWidget>
#include <QPushButton>
#include <QSpinBox>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace palpate {

namespace {

QSpinBox *portSpin(QWidget *parent, const QString &name)
{
    auto *s = new QSpinBox(parent);
    s->setObjectName(name);
    s->setRange(1, 65535);
    return s;
}

QLineEdit *aetEdit(QWidget *parent, const QString &name)
{
    auto *e = new QLineEdit(parent);
    e->setObjectName(name);
    e->setMaxLength(16);
    return e;
}

} // namespace

PacsServersPage::PacsServersPage(const QList<PacsServer> &servers, QWidget *parent)
    : QWidget(parent), m_servers(servers), m_list(new QListWidget(this)), m_name(new QLineEdit(this)),
      m_calledAet(aetEdit(this, QStringLiteral("pacsCalledAetEdit"))), m_host(new QLineEdit(this)),
      m_port(portSpin(this, QStringLiteral("pacsPortSpin"))),
      m_callingAet(aetEdit(this, QStringLiteral("pacsCallingAetEdit"))), m_method(new QComboBox(this)),
      m_moveAet(aetEdit(this, QStringLiteral("pacsMoveAetEdit"))),
      m_movePort(portSpin(this, QStringLiteral("pacsMovePortSpin"))), m_add(new QPushButton(tr("&Add"), this)),
      m_remove(new QPushButton(tr("&Remove"), this)), m_test(new QPushButton(tr("&Test"), this)),
      m_testResult(new QLabel(this))
{
    setObjectName(QStringLiteral("pacsServersPage"));
    m_list->setObjectName(QStringLiteral("pacsServerList"));
    m_name->setObjectName(QStringLiteral("pacsServerNameEdit"));
    m_host->setObjectName(QStringLiteral("pacsHostEdit"));
    m_method->setObjectName(QStringLiteral("pacsRetrieveMethodCombo"));
    m_method->addItem(tr("C-GET (over the query's connection)"));
    m_method->addItem(tr("C-MOVE (into Palpate's storage SCP)"));
    m_add->setObjectName(QStringLiteral("pacsAddServerButton"));
    m_remove->setObjectName(QStringLiteral("pacsRemoveServerButton"));
    m_test->setObjectName(QStringLiteral("pacsTestServerButton"));
    m_testResult->setObjectName(QStringLiteral("pacsTestResultLabel"));
    m_testResult->setWordWrap(true);
    m_moveAet->setToolTip(tr("The AE title the server knows Palpate's storage SCP by (its C-MOVE destination)"));
    m_movePort->setToolTip(tr("The port Palpate listens on for the server's C-STORE during a C-MOVE"));

    auto *form = new QFormLayout;
    form->addRow(tr("Name:"), m_name);
    form->addRow(tr("Called AE title:"), m_calledAet);
    form->addRow(tr("Host:"), m_host);
    form->addRow(tr("Port:"), m_port);
    form->addRow(tr("Calling AE title:"), m_callingAet);
    form->addRow(tr("Retrieve by:"), m_method);
    form->addRow(tr("Storage AE title (C-MOVE):"), m_moveAet);
    form->addRow(tr("Storage port (C-MOVE):"), m_movePort);
    auto *testRow = new QHBoxLayout;
    testRow->addWidget(m_test);
    testRow->addWidget(m_testResult, 1);
    form->addRow(testRow);

    auto *listButtons = new QHBoxLayout;
    listButtons->addWidget(m_add);
    listButtons->addWidget(m_remove);
    auto *left = new QVBoxLayout;
    left->addWidget(m_list, 1);
    left->addLayout(listButtons);
    auto *layout = new QHBoxLayout(this);
    layout->addLayout(left, 1);
    layout->addLayout(form, 2);

    for (const PacsServer &s : m_servers)
        m_list->addItem(s.displayName());
    connect(m_list, &QListWidget::currentRowChanged, this, [this](int row) {
        storeEdits();
        showServer(row);
    });
    connect(m_add, &QPushButton::clicked, this, &PacsServersPage::addServer);
    connect(m_remove, &QPushButton::clicked, this, &PacsServersPage::removeServer);
    connect(m_test, &QPushButton::clicked, this, &PacsServersPage::testServer);
    connect(m_method, &QComboBox::currentIndexChanged, this, &PacsServersPage::updateMoveFields);
    connect(m_name, &QLineEdit::textEdited, this, [this](const QString &t) {
        if (QListWidgetItem *item = m_list->item(m_shown))
            item->setText(t.isEmpty() ? tr("(unnamed)") : t);
    });
    connect(&m_echo, &QFutureWatcher<QString>::finished, this, [this] {
        const QString error = m_echo.result();
        m_test->setEnabled(true);
        m_testResult->setText(error.isEmpty() ? tr("The server answered C-ECHO.") : error);
        m_testResult->setStyleSheet(
            error.isEmpty() ? QStringLiteral("color: #207020;") : QStringLiteral("color: #b00020;"));
    });
    if (!m_servers.isEmpty())
        m_list->setCurrentRow(0);
    else
        showServer(-1);
}

PacsServersPage::~PacsServersPage()
{
    m_echo.waitForFinished(); // within PacsAssociation's connect timeout
}

void PacsServersPage::showServer(int row)
{
    m_shown = row;
    const bool valid = row >= 0 && row < m_servers.size();
    const PacsServer s = valid ? m_servers[row] : PacsServer {};
    for (QWidget *w : std::initializer_list<QWidget *> {
             m_name, m_calledAet, m_host, m_port, m_callingAet, m_method, m_moveAet, m_movePort, m_remove, m_test })
        w->setEnabled(valid);
    m_name->setText(s.name);
    m_calledAet->setText(s.calledAeTitle);
    m_host->setText(s.host);
    m_port->setValue(s.port);
    m_callingAet->setText(s.callingAeTitle);
    m_method->setCurrentIndex(s.retrieveMethod == PacsServer::RetrieveMethod::Move ? 1 : 0);
    m_moveAet->setText(s.moveAeTitle);
    m_movePort->setValue(s.movePort);
    m_testResult->clear();
    updateMoveFields();
}

void PacsServersPage::storeEdits()
{
    if (m_shown < 0 || m_shown >= m_servers.size())
        return;
    PacsServer &s = m_servers[m_shown];
    s.name = m_name->text().trimmed();
    s.calledAeTitle = m_calledAet->text().trimmed();
    s.host = m_host->text().trimmed();
    s.port = m_port->value();
    s.callingAeTitle = m_callingAet->text().trimmed();
    s.retrieveMethod
        = m_method->currentIndex() == 1 ? PacsServer::RetrieveMethod::Move : PacsServer::RetrieveMethod::Get;
    s.moveAeTitle = m_moveAet->text().trimmed();
    s.movePort = m_movePort->value();
}

void PacsServersPage::updateMoveFields()
{
    const bool move = m_method->currentIndex() == 1 && m_shown >= 0;
    m_moveAet->setEnabled(move);
    m_movePort->setEnabled(move);
}

QList<PacsServer> PacsServersPage::servers() const
{
    const_cast<PacsServersPage *>(this)->storeEdits();
    return m_servers;
}

QString PacsServersPage::validationError() const
{
    for (const PacsServer &s : servers()) {
        if (const QString why = s.validationError(); !why.isEmpty())
            return tr("DICOM server \"%1\": %2").arg(s.displayName(), why);
    }
    return {};
}

void PacsServersPage::addServer()
{
    storeEdits();
    PacsServer s;
    s.name = tr("New server");
    s.calledAeTitle = QStringLiteral("ORTHANC");
    s.host = QStringLiteral("localhost");
    s.port = 4242;
    m_servers.append(s);
    m_list->addItem(s.name);
    m_list->setCurrentRow(int(m_servers.size()) - 1);
    m_name->setFocus();
    m_name->selectAll();
}

void PacsServersPage::removeServer()
{
    const int row = m_shown;
    if (row < 0 || row >= m_servers.size())
        return;
    m_shown = -1; // the edits of the removed entry are dropped, not stored into its neighbour
    m_servers.removeAt(row);
    delete m_list->takeItem(row);
    showServer(m_list->currentRow());
}

void PacsServersPage::testServer()
{
    storeEdits();
    if (m_shown < 0 || m_echo.isRunning())
        return;
    const PacsServer s = m_servers[m_shown];
    if (const QString why = s.validationError(); !why.isEmpty()) {
        m_testResult->setText(tr("Cannot test: %1.").arg(why));
        m_testResult->setStyleSheet(QStringLiteral("color: #b00020;"));
        return;
    }
    m_test->setEnabled(false);
    m_testResult->setStyleSheet({});
    m_testResult->setText(tr("Sending C-ECHO to %1…").arg(s.address()));
    m_echo.setFuture(QtConcurrent::run([s] { return PacsClient(s).echo(); }));
}

} // namespace palpate
