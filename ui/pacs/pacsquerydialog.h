// SPDX-License-Identifier: MIT
#pragma once

#include "core/pacs/pacsclient.h"
#include "core/pacs/pacsretriever.h"

#include <QDialog>
#include <QFutureWatcher>

class QComboBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QSortFilterProxyModel;
class QTreeView;

namespace palpate {

class PacsRetrieveJob;
class PacsStudyModel;

// File ▸ Query/Retrieve: search a configured DICOM server (patient name with wildcards, patient ID, study date
// range, modality, accession number), browse the studies and their series, and retrieve a series or a whole study
// into the cache. Queries and retrieval run on worker threads; the dialog and the window stay responsive, the
// progress bar counts instances received of expected, and Cancel leaves no partial series. A retrieved series is
// announced by seriesRetrieved (the window opens it as it opens a folder).
class PacsQueryDialog : public QDialog
{
    Q_OBJECT
public:
    explicit PacsQueryDialog(QWidget *parent = nullptr);
    ~PacsQueryDialog() override;

    void setServers(const QList<PacsServer> &servers);
    PacsQuery query() const;
    PacsStudyModel *model() const { return m_model; }
    bool isBusy() const;

public Q_SLOTS:
    void search();
    void retrieveSelected();
    void cancelRetrieve();
    void reject() override; // Close and Escape: hide, cancelling a running retrieve

Q_SIGNALS:
    void seriesRetrieved(const QString &folder);

private:
    void showFindResult(const PacsFindResult &result);
    void retrieveFinished(const QList<PacsRetrieveResult> &results);
    void setStatus(const QString &text, bool error = false);
    void updateButtons();
    const PacsServer *currentServer() const;

    QList<PacsServer> m_servers;
    QComboBox *m_serverCombo;
    QLineEdit *m_patientName;
    QLineEdit *m_patientId;
    QLineEdit *m_dateFrom;
    QLineEdit *m_dateTo;
    QComboBox *m_modality;
    QLineEdit *m_accession;
    QPushButton *m_searchButton;
    QTreeView *m_view;
    PacsStudyModel *m_model;
    QSortFilterProxyModel *m_proxy;
    QLabel *m_status;
    QProgressBar *m_progress;
    QPushButton *m_retrieveButton;
    QPushButton *m_cancelButton;
    QFutureWatcher<PacsFindResult> m_findWatcher;
    PacsRetrieveJob *m_job;
};

} // namespace palpate
