// SPDX-License-Identifier: MIT
#include "ui/window/mainwindow.h"

#include "core/io/volumeinfo.h"
#include "core/io/volumeloader.h"
#include "core/tf/initialtransferfunction.h"
#include "ui/deform/deformationactions.h"
#include "ui/files/filedrophandler.h"
#include "ui/files/metadatapanel.h"
#include "ui/files/recentfiles.h"
#include "ui/files/screenshotaction.h"
#include "ui/files/sessionactions.h"
#include "ui/files/volumeopener.h"
#include "ui/pacs/pacsqueryaction.h"
#include "ui/tf/transferfunctiondock.h"
#include "ui/tools/toolcontroller.h"
#include "ui/views/cursorinfo.h"
#include "ui/views/sliceview.h"
#include "ui/views/viewlayout.h"
#include "ui/views/volumeview.h"
#include "ui/window/controlsdialog.h"
#include "ui/window/historydock.h"
#include "ui/window/inspectionmenus.h"
#include "ui/window/layoutmenu.h"
#include "ui/window/preferences.h"
#include "ui/window/unsavedchangesguard.h"
#include "ui/window/viewmenu.h"
#include "ui/window/workspace.h"

#include <QAction>
#include <QApplication>
#include <QCloseEvent>
#include <QDockWidget>
#include <QFileDialog>
#include <QFileInfo>
#include <QKeySequence>
#include <QLabel>
#include <QMenuBar>
#include <QMessageBox>
#include <QStatusBar>
#include <QToolBar>

namespace palpate {

MainWindow::MainWindow(QWidget *parent) : QMainWindow(parent), m_workspace(new Workspace(this))
{
    setObjectName(QStringLiteral("mainWindow"));
    m_view = new VolumeView(this);
    m_view->setObjectName(QStringLiteral("volumeView"));
    m_layout = new ViewLayout(m_view, m_workspace, this); // the 3D view and the three slices, 2×2 at first
    setCentralWidget(m_layout);
    resize(1280, 860);

    connect(m_workspace, &Workspace::volumeChanged, m_view, [this](ConstVolumePtr v) {
        // A first choice of TF that would have shown almost nothing (initialTransferFunction fell back): say so.
        const QString note = v ? chooseInitialTransferFunction(*v).fallbackNote : QString();
        if (note.isEmpty())
            statusBar()->clearMessage();
        else
            statusBar()->showMessage(note, 20000);
        m_view->setVolume(std::move(v));
        updateStatus();
        updateTitle();
    });
    connect(m_workspace, &Workspace::transferFunctionChanged, m_view, &VolumeView::setTransferFunction);
    connect(m_workspace, &Workspace::unsavedChangesChanged, this, &MainWindow::updateTitle);
    m_view->setDisplacementField(&m_workspace->deformation().field());
    connect(m_workspace, &Workspace::deformationChanged, m_view, &VolumeView::displacementChanged);
    connect(m_workspace, &Workspace::deformationReplaced, m_view,
        [this] { m_view->setDisplacementField(&m_workspace->deformation().field()); });

    m_tools = new ToolController(m_workspace, m_view, this);
    addToolBar(m_tools->createToolBar(this));
    createDocks();
    createMenus();
    createStatusBar();
    connectFileSources();
    applyPreferences(Preferences::load(), m_workspace, m_view);
    updateTitle();
}

void MainWindow::connectFileSources()
{
    // Recent files, dropped files and sessions open through the same paths as File ▸ Open.
    auto openPath = [this](const QString &path) {
        if (FileDropHandler::isSessionPath(path))
            m_sessions->openSessionInteractively(path);
        else
            openVolume(path);
    };
    connect(m_recent, &RecentFiles::openRequested, this, openPath);
    connect(m_workspace, &Workspace::volumeChanged, m_recent, [this] { m_recent->add(m_workspace->source()); });
    connect(m_sessions, &SessionActions::sessionOpened, m_recent, &RecentFiles::add);
    connect(m_sessions, &SessionActions::sessionSaved, m_recent, &RecentFiles::add);
    new FileDropHandler(
        this, [this](const QString &p) { openVolume(p); },
        [this](const QString &p) { m_sessions->openSessionInteractively(p); });
}

void MainWindow::createDocks()
{
    m_tfDock = new TransferFunctionDock(m_workspace->undoStack(), this);
    addDockWidget(Qt::RightDockWidgetArea, m_tfDock);
    connect(m_tfDock, &TransferFunctionDock::transferFunctionChanged, m_workspace, &Workspace::setTransferFunction);
    connect(m_workspace, &Workspace::transferFunctionChanged, m_tfDock, [this](const TransferFunction &tf) {
        if (!(m_tfDock->transferFunction() == tf))
            m_tfDock->setTransferFunction(tf);
    });
    connect(m_workspace, &Workspace::volumeChanged, m_tfDock, [this](const ConstVolumePtr &v) {
        if (v)
            m_tfDock->setVolumeHistogram(v->histogram(), v->minValue(), v->maxValue());
    });

    auto *metadataDock = new QDockWidget(tr("Metadata"), this);
    metadataDock->setObjectName(QStringLiteral("metadataDock"));
    m_metadataPanel = new MetadataPanel(metadataDock);
    metadataDock->setWidget(m_metadataPanel);
    addDockWidget(Qt::RightDockWidgetArea, metadataDock);
    tabifyDockWidget(m_tfDock, metadataDock);
    tabifyDockWidget(metadataDock, new HistoryDock(m_workspace->undoStack(), this));
    m_tfDock->raise();
}

MainWindow::~MainWindow()
{
    // The workspace (the first child) is deleted first and its undo stack signals on the way out (cleanChanged,
    // indexChanged): nothing may hear that once this window is half destroyed (UBSan: QWidget downcast to MainWindow).
    m_workspace->undoStack()->disconnect();
    m_workspace->disconnect();
}

void MainWindow::createMenus()
{
    QMenu *file = menuBar()->addMenu(tr("&File"));
    file->setObjectName(QStringLiteral("fileMenu"));
    QAction *open = file->addAction(tr("&Open File…"), this, &MainWindow::showOpenFileDialog);
    open->setObjectName(QStringLiteral("actionOpenFile"));
    open->setShortcut(QKeySequence::Open);
    QAction *openFolder = file->addAction(tr("Open DICOM &Folder…"), this, &MainWindow::showOpenFolderDialog);
    openFolder->setObjectName(QStringLiteral("actionOpenFolder"));
    openFolder->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_O));
    file->addAction(new PacsQueryAction(this)); // File ▸ Query/Retrieve…: a series from a DICOM server
    QMenu *phantoms = file->addMenu(tr("Open &Phantom"));
    phantoms->setObjectName(QStringLiteral("phantomMenu"));
    const std::pair<QString, QString> builtins[] = {
        { tr("Shepp–Logan Head (256³)"), QStringLiteral("phantom:shepp-logan") },
        { tr("Spherical Shell (128³)"), QStringLiteral("phantom:shell:128") },
        { tr("Hydrogen Orbital (128³)"), QStringLiteral("phantom:orbital:128") },
    };
    for (const auto &[label, source] : builtins) {
        QAction *a = phantoms->addAction(label, this, [this, s = source] { openVolume(s); });
        a->setObjectName(QStringLiteral("actionOpen_") + QString(source).replace(u':', u'_'));
    }
    m_deformActions = new DeformationActions(this, m_workspace, m_tools);
    m_deformActions->addFileActions(file);
    m_deformActions->addEditMenu(menuBar());
    file->addSeparator();
    m_recent = new RecentFiles(this);
    file->addMenu(m_recent->createMenu(file));
    file->addSeparator();
    m_sessions = new SessionActions(this, m_layout);
    m_sessions->addTo(file, nullptr);
    file->addSeparator();
    file->addAction(new ScreenshotAction(m_layout, m_workspace, this));
    file->addAction(createPreferencesAction(this, m_workspace, m_view));
    file->addSeparator();
    QAction *quit = file->addAction(tr("&Quit"), this, &QWidget::close);
    quit->setObjectName(QStringLiteral("actionQuit"));
    quit->setShortcut(QKeySequence::Quit);

    QMenu *viewMenu = createViewMenu(this, m_view);
    viewMenu->addSeparator();
    QMenu *panels = viewMenu->addMenu(tr("&Panels"));
    panels->setObjectName(QStringLiteral("panelsMenu"));
    for (QDockWidget *dock : findChildren<QDockWidget *>())
        panels->addAction(dock->toggleViewAction());
    viewMenu->addSeparator();
    addLayoutMenu(viewMenu, m_layout);
    addOverlaysMenu(viewMenu, m_layout);
    menuBar()->addMenu(viewMenu);
    m_deformActions->addDeformationMenu(menuBar());

    QMenu *help = menuBar()->addMenu(tr("&Help"));
    help->setObjectName(QStringLiteral("helpMenu"));
    QAction *controls = help->addAction(tr("&Controls"), this, [this] { ControlsDialog(this).exec(); });
    controls->setObjectName(QStringLiteral("actionControls"));
    controls->setShortcut(QKeySequence::HelpContents);
    QAction *about = help->addAction(tr("&About Palpate"), this, [this] {
        QMessageBox::about(this, tr("About Palpate"),
            tr("<b>Palpate %1</b><p>Inspect CT and MRI volumes with GPU ray casting and deform them "
               "interactively with 3D ChainMail on a displacement texture.</p>")
                .arg(QStringLiteral(PALPATE_VERSION)));
    });
    about->setObjectName(QStringLiteral("actionAbout"));
}

void MainWindow::createStatusBar()
{
    m_volumeLabel = new QLabel(this);
    m_volumeLabel->setObjectName(QStringLiteral("volumeLabel"));
    m_noticeLabel = new QLabel(this);
    m_noticeLabel->setObjectName(QStringLiteral("noticeLabel"));
    m_noticeLabel->setStyleSheet(QStringLiteral("color: #c07000;"));
    // The slice views' cursor read-out: position, voxel and value, displayed and at the tissue's rest position.
    auto *info = new CursorInfo(this);
    statusBar()->addWidget(info, 2);
    for (SliceOrientation o : { SliceOrientation::Axial, SliceOrientation::Coronal, SliceOrientation::Sagittal }) {
        SliceView *s = m_layout->sliceView(o);
        connect(s, &SliceView::cursorMoved, info, [this, s, info](const glm::dvec3 &lps) {
            if (const ConstVolumePtr v = m_workspace->volume())
                info->showSample(
                    CursorInfo::sample(*v, &m_workspace->deformation().field(), s->inverseIterations(), lps));
        });
        connect(s, &SliceView::cursorLeft, info, &CursorInfo::clearSample);
    }
    statusBar()->addWidget(m_volumeLabel, 1);
    statusBar()->addPermanentWidget(m_noticeLabel);
    connect(m_view, &VolumeView::noticeChanged, m_noticeLabel, &QLabel::setText);
    // A GL failure (out of GPU memory, a shader that does not build) is shown, and the app keeps running.
    connect(m_view, &VolumeView::glError, m_noticeLabel,
        [this](const QString &why) { m_noticeLabel->setText(tr("3D view: %1").arg(why)); });
}

void MainWindow::showOpenFileDialog()
{
    const QString path
        = QFileDialog::getOpenFileName(this, tr("Open Volume"), QFileInfo(m_workspace->source()).absolutePath(),
            tr("Volumes (*.raw *.den *.dat *.nrrd *.nhdr *.nii *.nii.gz *.hdr *.dcm *.ima DICOMDIR);;All files (*)"));
    if (!path.isEmpty())
        openVolume(path);
}

void MainWindow::showOpenFolderDialog()
{
    const QString dir = QFileDialog::getExistingDirectory(
        this, tr("Open DICOM Folder"), QFileInfo(m_workspace->source()).absolutePath());
    if (!dir.isEmpty())
        openVolume(dir);
}

bool MainWindow::openVolume(const QString &path, const LoadOptions &options)
{
    if (!m_deformActions->guard()->confirm(tr("open another volume")))
        return false;
    LoadOptions used = options; // with the series and RAW parameters the flow asked for, for sessions
    const LoadResult result = VolumeOpener::open(this, path, options, &used);
    if (result.cancelled)
        return false;
    if (!result.ok()) {
        m_lastError = result.message();
        QMessageBox box(QMessageBox::Warning, tr("Cannot open volume"),
            tr("Palpate could not open the volume; the current one is kept."), QMessageBox::Ok, this);
        box.setObjectName(QStringLiteral("openErrorBox"));
        box.setInformativeText(result.message());
        box.exec();
        return false;
    }
    applyLoadResult(result, path, used);
    if (!result.warnings.isEmpty()) {
        QMessageBox box(QMessageBox::Information, tr("Volume loaded with warnings"),
            result.warnings.join(QLatin1Char('\n')), QMessageBox::Ok, this);
        box.setObjectName(QStringLiteral("openWarningBox"));
        box.exec();
    }
    return true;
}

LoadResult MainWindow::openVolumeQuietly(const QString &path, const LoadOptions &options)
{
    LoadResult result = loadVolume(path, options);
    if (result.ok())
        applyLoadResult(result, path, options);
    else
        m_lastError = result.message();
    return result;
}

void MainWindow::applyLoadResult(const LoadResult &result, const QString &source, const LoadOptions &options)
{
    m_lastError.clear();
    m_workspace->setVolume(result.volume, source, options);
    m_metadataPanel->setVolume(result.volume, source, result.warnings);
}

void MainWindow::closeEvent(QCloseEvent *event)
{
    if (m_deformActions->guard()->confirm(tr("close the window")))
        QMainWindow::closeEvent(event);
    else
        event->ignore();
}

void MainWindow::updateTitle()
{
    const QString source = m_workspace->source();
    const QString name = source.startsWith(u"phantom:") ? source : QFileInfo(source).fileName();
    setWindowTitle(QStringLiteral("%1[*] — Palpate").arg(name.isEmpty() ? tr("No volume") : name));
    setWindowModified(m_workspace->hasUnsavedChanges());
}

void MainWindow::updateStatus()
{
    const ConstVolumePtr v = m_workspace->volume();
    m_volumeLabel->setText(v ? volumeSummary(*v) : tr("No volume"));
}

} // namespace palpate
