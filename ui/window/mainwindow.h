// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/io/loadresult.h"

#include <QMainWindow>

class QLabel;
class QActionGroup;

namespace palpate {

class DeformationActions;
class MetadataPanel;
class RecentFiles;
class SessionActions;
class ToolController;
class TransferFunctionDock;
class ViewLayout;
class VolumeView;
class Workspace;

// The main window: the 3D view and the axial, coronal and sagittal slices in the centre (View ▸ Layout), the
// transfer function, metadata and history docks around it, menus (files, sessions, recent files, export,
// preferences, editing, view, deformation, help), a tool bar and a status bar with the cursor read-out.
// It owns the Workspace; everything else observes it.
class MainWindow : public QMainWindow
{
    Q_OBJECT
public:
    explicit MainWindow(QWidget *parent = nullptr);
    ~MainWindow() override;

    Workspace *workspace() const { return m_workspace; }
    VolumeView *volumeView() const { return m_view; }
    ViewLayout *viewLayout() const { return m_layout; }
    SessionActions *sessionActions() const { return m_sessions; }
    ToolController *toolController() const { return m_tools; }
    DeformationActions *deformationActions() const { return m_deformActions; }

    // The path File ▸ Open takes (and `palpate FILE`): load off the GUI thread with progress, ask for what a
    // headerless file does not say, and on failure show the reason and keep the current volume.
    // Returns true when a volume was loaded.
    bool openVolume(const QString &path, const LoadOptions &options = {});
    // Without dialogs (for tests and the command line): the same load, errors returned rather than shown.
    LoadResult openVolumeQuietly(const QString &path, const LoadOptions &options = {});

    QString lastError() const { return m_lastError; }

public Q_SLOTS:
    void showOpenFileDialog();
    void showOpenFolderDialog();

protected:
    void closeEvent(QCloseEvent *event) override; // asks about unsaved deformation first

private:
    void createDocks();
    void createMenus();
    void createStatusBar();
    void connectFileSources();
    void applyLoadResult(const LoadResult &result, const QString &source, const LoadOptions &options);
    void updateTitle();
    void updateStatus();

    Workspace *m_workspace = nullptr;
    VolumeView *m_view = nullptr;
    ViewLayout *m_layout = nullptr;
    SessionActions *m_sessions = nullptr;
    RecentFiles *m_recent = nullptr;
    TransferFunctionDock *m_tfDock = nullptr;
    MetadataPanel *m_metadataPanel = nullptr;
    QLabel *m_volumeLabel = nullptr;
    QLabel *m_noticeLabel = nullptr;
    QString m_lastError;
    ToolController *m_tools = nullptr;
    DeformationActions *m_deformActions = nullptr;
};

} // namespace palpate
