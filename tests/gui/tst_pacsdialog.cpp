// SPDX-License-Identifier: MIT
// File ▸ Query/Retrieve and Preferences ▸ DICOM servers driven with real key and mouse events against Orthanc:
// open the dialog by its shortcut, type a patient name, search, expand the study, pick its series, retrieve it, and
// the volume opens (and lands in File ▸ Open Recent); Cancel or Escape in the middle of a C-MOVE leaves no series
// and opens nothing; an unreachable server says so and keeps the current volume;
// the Test button answers in words within 5 s. PALPATE_PACS_SCREENSHOT=FILE.png saves the dialog after the
// retrieve (docs/pacs-dialog.png).
#include "common/guitestmain.h"
#include "common/orthancserver.h"
#include "common/pacstestdata.h"

#include "core/io/volumeloader.h"
#include "core/pacs/pacscache.h"
#include "core/pacs/pacsserversettings.h"
#include "ui/files/recentfiles.h"
#include "ui/pacs/pacsquerydialog.h"
#include "ui/pacs/pacsserverspage.h"
#include "ui/pacs/pacsstudymodel.h"
#include "ui/window/mainwindow.h"
#include "ui/window/workspace.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QLabel>
#include <QLineEdit>
#include <QMessageBox>
#include <QProgressBar>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTreeView>

using namespace palpate;
using palpate::test::OrthancServer;
using palpate::test::PacsTestData;

namespace {

const QString kCtScript = QStringLiteral(PALPATE_SOURCE_DIR "/tests/integration/scripts/make_ct_series.py");

void click(QWidget *w)
{
    QVERIFY(w && w->isVisible());
    QTest::mouseClick(w, Qt::LeftButton, {}, w->rect().center());
}

void clickIndex(QTreeView *view, const QModelIndex &index)
{
    view->scrollTo(index);
    QTest::mouseClick(view->viewport(), Qt::LeftButton, {}, view->visualRect(index).center());
}

} // namespace

class TestPacsDialog : public QObject
{
    Q_OBJECT

    std::unique_ptr<OrthancServer> m_orthanc;
    QTemporaryDir m_data;
    PacsTestData m_set;

private Q_SLOTS:
    void initTestCase()
    {
        // Settings, the recent list and the cache under ~/.qttest, never the user's.
        QStandardPaths::setTestModeEnabled(true);
        QCoreApplication::setOrganizationName(QStringLiteral("PalpateTest"));
        QSettings().clear();
        QDir(PacsCache::defaultRoot()).removeRecursively();
        if (const QString missing = OrthancServer::missingTools(); !missing.isEmpty())
            QSKIP(qPrintable(missing));
        const QString ct = m_data.filePath(QStringLiteral("ct"));
        QVERIFY(QDir().mkpath(ct));
        bool absent = false;
        const QString generated = m_set.generate(kCtScript, ct, 48, &absent);
        if (absent)
            QSKIP(qPrintable(generated));
        QVERIFY2(generated.isEmpty(), qPrintable(generated));
        m_orthanc = std::make_unique<OrthancServer>();
        const QString started = m_orthanc->start();
        QVERIFY2(started.isEmpty(), qPrintable(started));
        const QString stored = m_orthanc->store(QStringList { ct } + PacsTestData::pydicomFiles());
        QVERIFY2(stored.isEmpty(), qPrintable(stored));
    }

    void queryExpandRetrieveOpens()
    {
        PacsServer unreachable = m_orthanc->server();
        unreachable.name = QStringLiteral("Nobody home");
        unreachable.port = OrthancServer::freePort();
        PacsServerSettings::save({ m_orthanc->server(), unreachable });

        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        window.activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(&window));
        QTest::keyClick(&window, Qt::Key_R, Qt::ControlModifier | Qt::AltModifier); // File ▸ Query/Retrieve…
        PacsQueryDialog *dialog = nullptr;
        QTRY_VERIFY(
            (dialog = window.findChild<PacsQueryDialog *>(QStringLiteral("pacsQueryDialog"))) && dialog->isVisible());
        QVERIFY(QTest::qWaitForWindowExposed(dialog));
        QAbstractItemModelTester tester(dialog->model(), QAbstractItemModelTester::FailureReportingMode::QtTest);

        auto *name = dialog->findChild<QLineEdit *>(QStringLiteral("pacsPatientNameEdit"));
        auto *search = dialog->findChild<QPushButton *>(QStringLiteral("pacsSearchButton"));
        auto *view = dialog->findChild<QTreeView *>(QStringLiteral("pacsStudyView"));
        auto *status = dialog->findChild<QLabel *>(QStringLiteral("pacsStatusLabel"));
        auto *retrieve = dialog->findChild<QPushButton *>(QStringLiteral("pacsRetrieveButton"));
        QVERIFY(name && search && view && status && retrieve);

        // Nothing matches: the dialog says so.
        click(name);
        QTest::keyClicks(name, QStringLiteral("Nobody*"));
        QTest::keyClick(name, Qt::Key_Return);
        QTRY_COMPARE_WITH_TIMEOUT(status->text(), QStringLiteral("No studies match."), 20000);

        name->clear();
        click(name);
        QTest::keyClicks(name, QStringLiteral("Palpate*"));
        click(search);
        QTRY_COMPARE_WITH_TIMEOUT(dialog->model()->rowCount(), 1, 20000);
        QTRY_VERIFY(search->isEnabled());
        const QModelIndex study = view->model()->index(0, 0);
        QCOMPARE(study.data().toString(), QStringLiteral("Palpate, Phantom"));
        QCOMPARE(view->model()->rowCount(study), 1);

        clickIndex(view, study);
        QTest::keyClick(view, Qt::Key_Right); // expands the study
        QTRY_VERIFY(view->isExpanded(study));
        const QModelIndex series = view->model()->index(0, 0, study);
        QCOMPARE(view->model()->index(0, PacsStudyModel::Instances, study).data().toString(), QStringLiteral("48"));
        clickIndex(view, series);
        QCOMPARE(view->currentIndex().data(PacsStudyModel::SeriesUidRole).toString(), m_set.ctSeriesUid);
        QVERIFY(retrieve->isEnabled());
        click(retrieve);

        const QString folder = PacsCache().seriesFolder(m_set.ctSeriesUid);
        QTRY_COMPARE_WITH_TIMEOUT(window.workspace()->source(), folder, 30000);
        const ConstVolumePtr opened = window.workspace()->volume();
        QVERIFY(opened);
        const LoadResult fromDisk = loadVolume(m_set.ctFolder);
        QVERIFY2(fromDisk.ok(), qPrintable(fromDisk.message()));
        QCOMPARE(opened->dims(), fromDisk.volume->dims());
        QCOMPARE(opened->byteSize(), fromDisk.volume->byteSize());
        QVERIFY(std::equal(static_cast<const char *>(opened->data()),
            static_cast<const char *>(opened->data()) + opened->byteSize(),
            static_cast<const char *>(fromDisk.volume->data())));
        QVERIFY(RecentFiles().files().contains(folder));
        QVERIFY(status->text().contains(QStringLiteral("Retrieved")));
        if (const QString shot = qEnvironmentVariable("PALPATE_PACS_SCREENSHOT"); !shot.isEmpty()) {
            // Every study on the server, expanded, the retrieved series selected.
            name->clear();
            click(search);
            QTRY_COMPARE_WITH_TIMEOUT(dialog->model()->rowCount(), 4, 20000);
            view->expandAll();
            const QModelIndexList hits = view->model()->match(view->model()->index(0, 0), PacsStudyModel::SeriesUidRole,
                m_set.ctSeriesUid, 1, Qt::MatchExactly | Qt::MatchRecursive);
            QCOMPARE(hits.size(), 1);
            view->setCurrentIndex(hits.front());
            QVERIFY(dialog->grab().save(shot));
        }

        // A server that does not answer: the error in words, and the volume that is open stays.
        auto *servers = dialog->findChild<QComboBox *>(QStringLiteral("pacsServerCombo"));
        QVERIFY(servers);
        click(servers);
        QTest::keyClick(servers->view() ? static_cast<QWidget *>(servers->view()) : servers, Qt::Key_Down);
        QTest::keyClick(servers->view() ? static_cast<QWidget *>(servers->view()) : servers, Qt::Key_Return);
        QTRY_COMPARE(servers->currentIndex(), 1);
        click(search);
        QTRY_VERIFY_WITH_TIMEOUT(status->text().contains(QStringLiteral("cannot connect")), 10000);
        QCOMPARE(dialog->model()->rowCount(), 0);
        QCOMPARE(window.workspace()->volume(), opened);
        dialog->reject();
    }

    void cancelLeavesNoSeries()
    {
        PacsServerSettings::save({ m_orthanc->server(PacsServer::RetrieveMethod::Move) });
        QDir(PacsCache::defaultRoot()).removeRecursively();
        MainWindow window;
        window.show();
        QVERIFY(QTest::qWaitForWindowExposed(&window));
        auto *action = window.findChild<QAction *>(QStringLiteral("actionQueryRetrieve"));
        QVERIFY(action);
        action->trigger();
        auto *dialog = window.findChild<PacsQueryDialog *>(QStringLiteral("pacsQueryDialog"));
        QVERIFY(dialog && dialog->isVisible());
        auto *name = dialog->findChild<QLineEdit *>(QStringLiteral("pacsPatientNameEdit"));
        auto *view = dialog->findChild<QTreeView *>(QStringLiteral("pacsStudyView"));
        auto *retrieve = dialog->findChild<QPushButton *>(QStringLiteral("pacsRetrieveButton"));
        auto *cancel = dialog->findChild<QPushButton *>(QStringLiteral("pacsCancelButton"));
        auto *progress = dialog->findChild<QProgressBar *>(QStringLiteral("pacsProgressBar"));
        auto *status = dialog->findChild<QLabel *>(QStringLiteral("pacsStatusLabel"));
        QVERIFY(name && view && retrieve && cancel && progress && status);
        click(name);
        QTest::keyClicks(name, QStringLiteral("Palpate*"));
        QTest::keyClick(name, Qt::Key_Return);
        QTRY_COMPARE_WITH_TIMEOUT(dialog->model()->rowCount(), 1, 20000);
        QTRY_VERIFY(retrieve->isEnabled());
        clickIndex(view, view->model()->index(0, 0)); // the study: all its series
        click(retrieve);
        // Orthanc sends about 20 instances a second here: Cancel lands in the middle of the 48.
        QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible() && progress->value() >= 2, 20000);
        click(cancel);
        QMessageBox *box = nullptr;
        QTRY_VERIFY_WITH_TIMEOUT(
            (box = dialog->findChild<QMessageBox *>(QStringLiteral("pacsRetrieveErrorBox"))), 20000);
        QVERIFY2(box->text().contains(QStringLiteral("cancelled")), qPrintable(box->text()));
        box->accept();
        QVERIFY(!window.workspace()->volume());
        const PacsCache cache;
        QVERIFY(!QDir(cache.seriesFolder(m_set.ctSeriesUid)).exists());
        QVERIFY(!QDir(cache.partialFolder(m_set.ctSeriesUid)).exists());
        QVERIFY(!progress->isVisible());
        QVERIFY(retrieve->isEnabled());

        // Escape in the middle of a retrieve closes the dialog at once and cancels: nothing kept, nothing opens.
        click(retrieve);
        QTRY_VERIFY_WITH_TIMEOUT(progress->isVisible() && progress->value() >= 2, 20000);
        QTest::keyClick(dialog, Qt::Key_Escape);
        QVERIFY(!dialog->isVisible());
        QTRY_VERIFY_WITH_TIMEOUT(!dialog->isBusy(), 20000);
        QVERIFY(!dialog->findChild<QMessageBox *>(QStringLiteral("pacsRetrieveErrorBox")));
        QVERIFY(!QDir(cache.seriesFolder(m_set.ctSeriesUid)).exists());
        QVERIFY(!QDir(cache.partialFolder(m_set.ctSeriesUid)).exists());
        QVERIFY(!window.workspace()->volume());
    }

    void testButtonAnswersInWords()
    {
        PacsServer bad = m_orthanc->server();
        bad.name = QStringLiteral("Wrong port");
        bad.port = OrthancServer::freePort();
        PacsServersPage page({ m_orthanc->server(), bad });
        page.show();
        QVERIFY(QTest::qWaitForWindowExposed(&page));
        auto *list = page.findChild<QWidget *>(QStringLiteral("pacsServerList"));
        auto *test = page.findChild<QPushButton *>(QStringLiteral("pacsTestServerButton"));
        auto *result = page.findChild<QLabel *>(QStringLiteral("pacsTestResultLabel"));
        auto *calling = page.findChild<QLineEdit *>(QStringLiteral("pacsCallingAetEdit"));
        QVERIFY(list && test && result && calling);
        QCOMPARE(calling->text(), QStringLiteral("PALPATE"));

        QElapsedTimer t;
        t.start();
        click(test);
        QTRY_VERIFY_WITH_TIMEOUT(result->text().contains(QStringLiteral("answered C-ECHO")), 5000);
        QVERIFY(t.elapsed() < 5000);

        click(list);
        QTest::keyClick(list, Qt::Key_Down);
        auto *port = page.findChild<QWidget *>(QStringLiteral("pacsPortSpin"));
        QVERIFY(port);
        t.restart();
        click(test);
        QTRY_VERIFY_WITH_TIMEOUT(result->text().contains(QStringLiteral("cannot connect")), 5000);
        QVERIFY(t.elapsed() < 5000);

        // An edit through the keyboard is what servers() returns (and Preferences saves).
        auto *host = page.findChild<QLineEdit *>(QStringLiteral("pacsHostEdit"));
        QVERIFY(host);
        click(host);
        host->selectAll();
        QTest::keyClicks(host, QStringLiteral("localhost"));
        QCOMPARE(page.servers().at(1).host, QStringLiteral("localhost"));
        QCOMPARE(page.validationError(), QString());
        auto *called = page.findChild<QLineEdit *>(QStringLiteral("pacsCalledAetEdit"));
        QVERIFY(called);
        called->clear();
        QVERIFY(page.validationError().contains(QStringLiteral("Wrong port")));
    }

    void cleanupTestCase() { m_orthanc.reset(); }
};

PALPATE_GUI_TEST_MAIN(TestPacsDialog)
#include "tst_pacsdialog.moc"
