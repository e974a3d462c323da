// SPDX-License-Identifier: MIT
#include "ui/pacs/pacsquerydialog.h"

#include "ui/pacs/pacsretrievejob.h"
#include "ui/pacs/pacsstudymodel.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QRegularExpressionValidator>
#include <QSortFilterProxyModel>
#include <QTreeView>
#include <QVBoxLayout>
#include <QtConcurrent>

namespace palpate {

namespace {

QLineEdit *dateEdit(QWidget *parent, const QString &name, const QString &placeholder)
{
    auto *e = new QLineEdit(parent);
    e->setObjectName(name);
    e->setPlaceholderText(placeholder);
    e->setValidator(new QRegularExpressionValidator(QRegularExpression(QStringLiteral("\\d{0,8}")), e));
    e->setMaxLength(8);
    return e;
}

} // namespace

PacsQueryDialog::PacsQueryDialog(QWidget *parent)
    : QDialog(parent), m_serverCombo(new QComboBox(this)), m_patientName(new QLineEdit(this)),
      m_patientId(new QLineEdit(this)), m_dateFrom(dateEdit(this, QStringLiteral("pacsDateFromEdit"), tr("YYYYMMDD"))),
      m_dateTo(dateEdit(this, QStringLiteral("pacsDateToEdit"), tr("YYYYMMDD"))), m_modality(new QComboBox(this)),
      m_accession(new QLineEdit(this)), m_searchButton(new QPushButton(tr("&Search"), this)),
      m_view(new QTreeView(this)), m_model(new PacsStudyModel(this)), m_proxy(new QSortFilterProxyModel(this)),
      m_status(new QLabel(this)), m_progress(new QProgressBar(this)),
      m_retrieveButton(new QPushButton(tr("&Retrieve"), this)),
      m_cancelButton(new QPushButton(tr("Cancel Retrieve"), this)), m_job(new PacsRetrieveJob(this))
{
    setObjectName(QStringLiteral("pacsQueryDialog"));
    setWindowTitle(tr("Query/Retrieve"));
    resize(900, 560);
    m_serverCombo->setObjectName(QStringLiteral("pacsServerCombo"));
    m_patientName->setObjectName(QStringLiteral("pacsPatientNameEdit"));
    m_patientName->setPlaceholderText(tr("e.g. DOE^J* (wildcards * and ?)"));
    m_patientId->setObjectName(QStringLiteral("pacsPatientIdEdit"));
    m_modality->setObjectName(QStringLiteral("pacsModalityCombo"));
    m_modality->setEditable(true);
    m_modality->addItems({ QString(), QStringLiteral("CT"), QStringLiteral("MR"), QStringLiteral("PT"),
        QStringLiteral("NM"), QStringLiteral("US"), QStringLiteral("CR"), QStringLiteral("DX"), QStringLiteral("XA"),
        QStringLiteral("RTDOSE") });
    m_accession->setObjectName(QStringLiteral("pacsAccessionEdit"));
    m_searchButton->setObjectName(QStringLiteral("pacsSearchButton"));
    m_searchButton->setDefault(true);
    m_status->setObjectName(QStringLiteral("pacsStatusLabel"));
    m_status->setWordWrap(true);
    m_status->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_progress->setObjectName(QStringLiteral("pacsProgressBar"));
    m_progress->setVisible(false);
    m_retrieveButton->setObjectName(QStringLiteral("pacsRetrieveButton"));
    m_retrieveButton->setToolTip(tr("Retrieve the selected series, or every series of the selected study"));
    m_cancelButton->setObjectName(QStringLiteral("pacsCancelButton"));
    m_cancelButton->setVisible(false);

    m_proxy->setSourceModel(m_model);
    m_proxy->setSortRole(PacsStudyModel::SortRole);
    m_view->setObjectName(QStringLiteral("pacsStudyView"));
    m_view->setModel(m_proxy);
    m_view->setSortingEnabled(true);
    m_view->sortByColumn(PacsStudyModel::StudyDate, Qt::DescendingOrder);
    m_view->setSelectionMode(QAbstractItemView::SingleSelection);
    m_view->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_view->setUniformRowHeights(true);
    m_view->header()->setSectionResizeMode(QHeaderView::ResizeToContents);

    auto *dates = new QHBoxLayout;
    dates->addWidget(m_dateFrom);
    dates->addWidget(new QLabel(tr("to"), this));
    dates->addWidget(m_dateTo);
    auto *form = new QFormLayout;
    form->addRow(tr("Server:"), m_serverCombo);
    form->addRow(tr("Patient name:"), m_patientName);
    form->addRow(tr("Patient ID:"), m_patientId);
    form->addRow(tr("Study date:"), dates);
    form->addRow(tr("Modality:"), m_modality);
    form->addRow(tr("Accession number:"), m_accession);
    auto *searchRow = new QHBoxLayout;
    searchRow->addStretch();
    searchRow->addWidget(m_searchButton);

    auto *close = new QDialogButtonBox(QDialogButtonBox::Close, this);
    close->setObjectName(QStringLiteral("pacsCloseButtons"));
    connect(close, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto *bottom = new QHBoxLayout;
    bottom->addWidget(m_progress, 1);
    bottom->addWidget(m_cancelButton);
    bottom->addWidget(m_retrieveButton);
    bottom->addWidget(close);

    auto *layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addLayout(searchRow);
    layout->addWidget(m_view, 1);
    layout->addWidget(m_status);
    layout->addLayout(bottom);

    connect(m_searchButton, &QPushButton::clicked, this, &PacsQueryDialog::search);
    for (QLineEdit *e : { m_patientName, m_patientId, m_dateFrom, m_dateTo, m_accession })
        connect(e, &QLineEdit::returnPressed, this, &PacsQueryDialog::search);
    connect(m_retrieveButton, &QPushButton::clicked, this, &PacsQueryDialog::retrieveSelected);
    connect(m_cancelButton, &QPushButton::clicked, this, &PacsQueryDialog::cancelRetrieve);
    connect(m_view, &QTreeView::doubleClicked, this, [this](const QModelIndex &i) {
        if (m_model->seriesAt(m_proxy->mapToSource(i)))
            retrieveSelected();
    });
    connect(m_view->selectionModel(), &QItemSelectionModel::currentChanged, this, &PacsQueryDialog::updateButtons);
    connect(&m_findWatcher, &QFutureWatcher<PacsFindResult>::finished, this,
        [this] { showFindResult(m_findWatcher.result()); });
    connect(m_job, &PacsRetrieveJob::progress, this,
        [this](int item, int items, const QString &label, int received, int expected) {
            m_progress->setMaximum(std::max(expected, 0)); // 0: busy indicator while the count is unknown
            m_progress->setValue(std::max(received, 0));
            m_progress->setFormat(items > 1
                    ? tr("%1 (%2 of %3): %v of %m instances").arg(label).arg(item + 1).arg(items)
                    : tr("%1: %v of %m instances").arg(label));
        });
    connect(m_job, &PacsRetrieveJob::finished, this, &PacsQueryDialog::retrieveFinished);
    updateButtons();
}

PacsQueryDialog::~PacsQueryDialog()
{
    m_job->cancel();
    m_job->waitForFinished();
    m_findWatcher.waitForFinished();
}

void PacsQueryDialog::setServers(const QList<PacsServer> &servers)
{
    m_servers = servers;
    m_serverCombo->clear();
    for (const PacsServer &s : servers)
        m_serverCombo->addItem(QStringLiteral("%1 (%2)").arg(s.displayName(), s.address()));
    if (servers.isEmpty())
        setStatus(tr("No DICOM server is configured: add one in File ▸ Preferences ▸ DICOM servers."), true);
    updateButtons();
}

const PacsServer *PacsQueryDialog::currentServer() const
{
    const int i = m_serverCombo->currentIndex();
    return i >= 0 && i < m_servers.size() ? &m_servers[i] : nullptr;
}

PacsQuery PacsQueryDialog::query() const
{
    PacsQuery q;
    q.patientName = m_patientName->text().trimmed();
    q.patientId = m_patientId->text().trimmed();
    q.studyDateFrom = m_dateFrom->text();
    q.studyDateTo = m_dateTo->text();
    q.modality = m_modality->currentText().trimmed();
    q.accessionNumber = m_accession->text().trimmed();
    return q;
}

bool PacsQueryDialog::isBusy() const
{
    return m_findWatcher.isRunning() || m_job->isRunning();
}

void PacsQueryDialog::setStatus(const QString &text, bool error)
{
    m_status->setText(text);
    m_status->setStyleSheet(error ? QStringLiteral("color: #b00020;") : QString());
}

void PacsQueryDialog::updateButtons()
{
    const bool busy = isBusy();
    m_searchButton->setEnabled(!busy && currentServer());
    const QModelIndex current = m_proxy->mapToSource(m_view->currentIndex());
    m_retrieveButton->setEnabled(!busy && currentServer() && m_model->studyAt(current));
    m_cancelButton->setVisible(m_job->isRunning());
    m_progress->setVisible(m_job->isRunning());
}

void PacsQueryDialog::search()
{
    const PacsServer *server = currentServer();
    if (!server || isBusy())
        return;
    const PacsQuery q = query();
    if (const QString why = q.validationError(); !why.isEmpty()) {
        setStatus(tr("Cannot search: %1.").arg(why), true);
        return;
    }
    setStatus(tr("Searching %1…").arg(server->displayName()));
    m_findWatcher.setFuture(QtConcurrent::run([s = *server, q] { return PacsClient(s).findStudies(q); }));
    updateButtons();
}

void PacsQueryDialog::showFindResult(const PacsFindResult &result)
{
    if (!result.ok()) {
        m_model->setStudies({});
        setStatus(result.error, true);
        updateButtons();
        return;
    }
    m_model->setStudies(result.studies);
    const qsizetype n = result.studies.size();
    QString text = n == 0 ? tr("No studies match.")
        : n == 1          ? tr("1 study found: expand it for its series.")
                          : tr("%1 studies found: expand a study for its series.").arg(n);
    if (!result.warnings.isEmpty())
        text += QLatin1Char(' ')
            + tr("Skipped %1 response(s) from the server, e.g. %2.")
                  .arg(result.warnings.size())
                  .arg(result.warnings.front());
    setStatus(text);
    if (!result.studies.isEmpty())
        m_view->setCurrentIndex(m_proxy->index(0, 0));
    updateButtons();
}

void PacsQueryDialog::retrieveSelected()
{
    const PacsServer *server = currentServer();
    const QModelIndex current = m_proxy->mapToSource(m_view->currentIndex());
    const PacsStudy *study = m_model->studyAt(current);
    if (!server || !study || isBusy())
        return;
    QList<PacsRetrieveJob::Item> items;
    auto add = [&](const PacsSeries &s) {
        PacsRetrieveJob::Item item;
        item.request.seriesUid = s.seriesUid;
        item.request.studyUid = study->studyUid;
        item.request.expectedInstances = s.instances;
        item.label = s.seriesDescription.isEmpty() ? tr("Series %1").arg(s.seriesNumber)
                                                   : tr("Series %1: %2").arg(s.seriesNumber, s.seriesDescription);
        items.append(item);
    };
    if (const PacsSeries *series = m_model->seriesAt(current))
        add(*series);
    else
        for (const PacsSeries &s : study->series)
            add(s);
    if (items.isEmpty()) {
        setStatus(tr("This study has no series to retrieve."), true);
        return;
    }
    m_progress->setRange(0, 0);
    m_progress->setFormat(items.front().label);
    setStatus(tr("Retrieving from %1 by %2…")
                  .arg(server->displayName(),
                      server->retrieveMethod == PacsServer::RetrieveMethod::Move ? tr("C-MOVE") : tr("C-GET")));
    m_job->start(*server, items);
    updateButtons();
}

void PacsQueryDialog::cancelRetrieve()
{
    m_job->cancel();
    m_cancelButton->setEnabled(false);
    setStatus(tr("Cancelling…"));
}

void PacsQueryDialog::retrieveFinished(const QList<PacsRetrieveResult> &results)
{
    m_cancelButton->setEnabled(true);
    updateButtons();
    QString biggest;
    int biggestCount = -1, complete = 0;
    for (const PacsRetrieveResult &r : results) {
        if (r.ok()) {
            ++complete;
            if (r.received > biggestCount) {
                biggestCount = r.received;
                biggest = r.folder;
            }
        }
    }
    const PacsRetrieveResult &last = results.back();
    if (!last.ok()) {
        QString text = last.error;
        if (complete > 0)
            text += QLatin1Char(' ')
                + tr("(The %1 series before it arrived complete and stay in the cache.)").arg(complete);
        setStatus(text, true);
        if (last.cancelled && !isVisible())
            return; // closed while retrieving: the user knows
        auto *box = new QMessageBox(last.cancelled ? QMessageBox::Information : QMessageBox::Warning,
            last.cancelled ? tr("Retrieve cancelled") : tr("Retrieve failed"), text, QMessageBox::Ok, this);
        box->setObjectName(QStringLiteral("pacsRetrieveErrorBox"));
        box->setAttribute(Qt::WA_DeleteOnClose);
        box->open();
        return;
    }
    setStatus(complete == 1 ? tr("Retrieved the series into %1.").arg(biggest)
                            : tr("Retrieved %1 series; opening the largest, %2.").arg(complete).arg(biggest));
    Q_EMIT seriesRetrieved(biggest);
}

void PacsQueryDialog::reject()
{
    // Closing cancels a retrieve without waiting for it (a stalled server answers only after its DIMSE timeout):
    // the dialog is only hidden, and the job ends in the background, keeping nothing.
    if (m_job->isRunning())
        cancelRetrieve();
    QDialog::reject();
}

} // namespace palpate
