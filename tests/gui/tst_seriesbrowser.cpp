// SPDX-License-Identifier: MIT
// Series browser model/dialog, metadata panel, RAW import dialog and the VolumeOpener flow (with the DICOM
// reader injected as the loader), driven through objectNames as a user would.
#include "core/io/dicomreader.h"
#include "core/io/dicomscanner.h"
#include "ui/files/metadatapanel.h"
#include "ui/files/rawimportdialog.h"
#include "ui/files/seriesbrowserdialog.h"
#include "ui/files/seriestablemodel.h"
#include "ui/files/volumeopener.h"

#include "common/ioclinicalreference.h"

#include <QAbstractItemModelTester>
#include <QApplication>
#include <QComboBox>
#include <QProgressDialog>
#include <QPushButton>
#include <QSpinBox>
#include <QTableView>
#include <QTableWidget>
#include <QTemporaryDir>
#include <QTimer>
#include <QtTest>

using namespace palpate;

namespace {

QString tf(const QString &name)
{
    return test::pydicomTestFiles() + QLatin1Char('/') + name;
}

// In a test that reads pydicom's files: skips it when they are not installed (the RAW and progress tests need none).
#define REQUIRE_PYDICOM_FILES()                                                                                        \
    do {                                                                                                               \
        if (!QFileInfo::exists(tf(QStringLiteral("dicomdirtests/DICOMDIR"))))                                          \
            QSKIP("python3-pydicom's test files are not installed");                                                   \
    } while (false)

// Runs `act` on the first visible dialog of type D once it is shown (polling, as exec() blocks the test).
template<typename D> void whenShown(std::function<void(D *)> act)
{
    auto *timer = new QTimer(qApp);
    QObject::connect(timer, &QTimer::timeout, [timer, act] {
        for (QWidget *w : QApplication::topLevelWidgets()) {
            if (auto *d = qobject_cast<D *>(w); d && d->isVisible()) {
                timer->stop();
                timer->deleteLater();
                act(d);
                return;
            }
        }
    });
    timer->start(20);
}

} // namespace

class TestSeriesBrowser : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void modelPassesTester()
    {
        REQUIRE_PYDICOM_FILES();
        SeriesTableModel model;
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        const auto series = scanDicom(tf(QStringLiteral("dicomdirtests/DICOMDIR")));
        QVERIFY(series.size() > 3);
        model.setSeries(series);
        QCOMPARE(model.rowCount(), int(series.size()));
        QCOMPARE(model.columnCount(), int(SeriesTableModel::ColumnCount));
        for (int r = 0; r < model.rowCount(); ++r) {
            QCOMPARE(model.index(r, 0).data(SeriesTableModel::SeriesIdRole).toString(), series[std::size_t(r)].id);
            QCOMPARE(model.index(r, SeriesTableModel::Modality).data().toString(), series[std::size_t(r)].modality);
        }
        model.setSeries({});
        QCOMPARE(model.rowCount(), 0);
    }

    void dialogPreselectsLargest()
    {
        REQUIRE_PYDICOM_FILES();
        const auto series = scanDicom(tf(QStringLiteral("dicomdirtests/98892001")));
        QCOMPARE(series.size(), std::size_t(3));
        SeriesBrowserDialog dlg(series);
        auto *view = dlg.findChild<QTableView *>(QStringLiteral("seriesTable"));
        auto *open = dlg.findChild<QPushButton *>(QStringLiteral("seriesOpenButton"));
        QVERIFY(view && open);
        const auto big
            = std::find_if(series.begin(), series.end(), [](const DicomSeriesInfo &s) { return s.sliceCount == 5; });
        QCOMPARE(dlg.selectedSeriesId(), big->id);
        QVERIFY(open->isEnabled());
        view->clearSelection();
        QVERIFY(!open->isEnabled());
        view->selectRow(0);
        QCOMPARE(dlg.selectedSeriesId(), series[0].id);
    }

    void metadataPanelShowsTags()
    {
        REQUIRE_PYDICOM_FILES();
        const LoadResult r = readDicom(tf(QStringLiteral("MR_small.dcm")));
        QVERIFY2(r.ok(), qPrintable(r.message()));
        MetadataPanel panel;
        panel.setVolume(r.volume, r.path, { QStringLiteral("example warning") });
        QVERIFY(panel.findChild<QTableWidget *>(QStringLiteral("metadataTable")));
        QCOMPARE(panel.valueFor(QStringLiteral("Modality")), QStringLiteral("MR"));
        QCOMPARE(panel.valueFor(QStringLiteral("WindowCenter")), QStringLiteral("600"));
        QCOMPARE(panel.valueFor(QStringLiteral("Dimensions")), QStringLiteral("64 × 64 × 1"));
        QCOMPARE(panel.valueFor(QStringLiteral("Warning")), QStringLiteral("example warning"));
        panel.clear();
        QCOMPARE(panel.table()->rowCount(), 0);
    }

    void rawDialogChecksSize()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("blob.raw"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(4096 + 62, '\0'));
        f.close();
        RawParameters known;
        known.headerSkip = 62;
        RawImportDialog dlg(path, known);
        QCOMPARE(dlg.parameters().dims.value(), glm::ivec3(16)); // 4096 bytes of uint8 after the header: a cube
        QVERIFY(dlg.consistent());
        auto *open = dlg.findChild<QPushButton *>(QStringLiteral("rawOpenButton"));
        auto *type = dlg.findChild<QComboBox *>(QStringLiteral("rawType"));
        auto *dimZ = dlg.findChild<QSpinBox *>(QStringLiteral("rawDimZ"));
        QVERIFY(open && type && dimZ);
        QVERIFY(open->isEnabled());
        type->setCurrentIndex(type->findData(int(VoxelType::UInt16)));
        QVERIFY(!dlg.consistent());
        QVERIFY(!open->isEnabled());
        dimZ->setValue(8);
        QVERIFY(dlg.consistent());
        QCOMPARE(dlg.parameters().type.value(), VoxelType::UInt16);
        dimZ->setValue(4);
        QTest::mouseClick(dlg.findChild<QPushButton *>(QStringLiteral("rawSkipFromSize")), Qt::LeftButton);
        QCOMPARE(dlg.parameters().headerSkip.value(), std::int64_t(4096 + 62 - 2048));
        QVERIFY(dlg.consistent());
    }

    void openerShowsSeriesBrowser()
    {
        REQUIRE_PYDICOM_FILES();
        whenShown<SeriesBrowserDialog>([](SeriesBrowserDialog *d) {
            QTest::mouseClick(d->findChild<QPushButton *>(QStringLiteral("seriesOpenButton")), Qt::LeftButton);
        });
        const LoadResult r = VolumeOpener::open(nullptr, tf(QStringLiteral("dicomdirtests/98892001")), {}, &readDicom);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(r.volume->dims(), glm::ivec3(16, 16, 5));
    }

    void openerCancelInBrowser()
    {
        REQUIRE_PYDICOM_FILES();
        whenShown<SeriesBrowserDialog>([](SeriesBrowserDialog *d) { d->reject(); });
        const LoadResult r = VolumeOpener::open(nullptr, tf(QStringLiteral("dicomdirtests/98892001")), {}, &readDicom);
        QVERIFY(r.cancelled);
        QVERIFY(!r.ok());
    }

    void openerAsksRawParameters()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("blob.raw"));
        QFile f(path);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(QByteArray(8 * 8 * 8, '\x07'));
        f.close();
        int calls = 0;
        // A stand-in for loadVolume's RAW path: headerless until dims and type are known.
        auto loader = [&calls](const QString &p, const LoadOptions &o) {
            ++calls;
            if (!o.raw.complete()) {
                LoadResult r = LoadResult::failure(p, QStringLiteral("headerless"));
                r.needsRawParameters = true;
                return r;
            }
            VolumeGeometry g;
            g.dims = *o.raw.dims;
            LoadResult r;
            r.path = p;
            r.volume = Volume::create(g, *o.raw.type);
            return r;
        };
        whenShown<RawImportDialog>([](RawImportDialog *d) {
            QTest::mouseClick(d->findChild<QPushButton *>(QStringLiteral("rawOpenButton")), Qt::LeftButton);
        });
        const LoadResult r = VolumeOpener::open(nullptr, path, {}, loader);
        QVERIFY2(r.ok(), qPrintable(r.message()));
        QCOMPARE(calls, 2);
        QCOMPARE(r.volume->dims(), glm::ivec3(8));
    }

    void openerCancelDuringLoad()
    {
        // The loader checks the progress callback; Cancel in the progress dialog must stop it.
        auto slow = [](const QString &p, const LoadOptions &o) {
            for (int i = 0; i < 500; ++i) {
                if (!o.progress(i / 500.0)) {
                    LoadResult r = LoadResult::failure(p, QStringLiteral("loading cancelled"));
                    r.cancelled = true;
                    return r;
                }
                QThread::msleep(10);
            }
            return LoadResult::failure(p, QStringLiteral("not cancelled"));
        };
        whenShown<QProgressDialog>(
            [](QProgressDialog *d) { QTest::mouseClick(d->findChild<QPushButton *>(), Qt::LeftButton); });
        const LoadResult r = VolumeOpener::open(nullptr, QStringLiteral("/nonexistent.raw"), {}, slow);
        QVERIFY2(r.cancelled, qPrintable(r.error));
    }
};

QTEST_MAIN(TestSeriesBrowser)
#include "tst_seriesbrowser.moc"
