// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QString>

#include <functional>

class QAction;
class QActionGroup;
class QMainWindow;
class QMenu;
class QMenuBar;

namespace palpate {

class ToolController;
class UnsavedChangesGuard;
class Workspace;

// The deformation's menu actions (Tomviz-style small reaction class, STYLE.md item 15):
//  - Edit: Undo / Redo from the workspace's QUndoStack (Ctrl+Z; Ctrl+Shift+Z and Ctrl+Y), disabled mid-stroke;
//  - Deformation: the probe modes and radius, grid resolution (undoable), Reset (undoable), ChainMail limits;
//  - File: Save deformation state, Load deformation state (undoable), Export displacement field (ITK / Slicer).
// Errors are shown in words and the current deformation is kept. Paths come from file dialogs, or from a
// provider that tests set.
class DeformationActions : public QObject
{
    Q_OBJECT
public:
    enum class PathKind { SaveState, LoadState, Export, ExportStrokes, ReplayStrokes };
    // Returns the chosen path, or an empty string when the user cancelled.
    using PathProvider = std::function<QString(PathKind kind, const QString &suggestion)>;

    static constexpr int gridTargets[] = { 16, 24, 32, 48, 64, 96, 128 };

    DeformationActions(QMainWindow *window, Workspace *workspace, ToolController *tools);

    void addFileActions(QMenu *file);
    QMenu *addEditMenu(QMenuBar *bar);
    QMenu *addDeformationMenu(QMenuBar *bar);

    void setPathProvider(PathProvider provider) { m_paths = std::move(provider); }
    UnsavedChangesGuard *guard() const { return m_guard; }

    // Without dialogs; false with the reason in lastError(). Each keeps the current deformation on failure.
    bool saveState(const QString &path);
    bool loadState(const QString &path);
    bool exportField(const QString &path);
    // The stroke log as a strokes script (palpate --strokes), and a script played back, one undo step per stroke.
    bool exportStrokes(const QString &path);
    bool replayStrokes(const QString &path);
    bool setGridTarget(int target); // undoable; false when the grid already has that size or there is no volume
    void resetDeformation(); // undoable

    // The interactive forms: ask for a path (and, before a load, about unsaved work); show errors in words.
    bool saveStateInteractively();
    bool loadStateInteractively();
    bool exportFieldInteractively();
    bool exportStrokesInteractively();
    bool replayStrokesInteractively();

    QString lastError() const { return m_lastError; }
    QAction *undoAction() const { return m_undo; }

private:
    QString askPath(PathKind kind, const QString &suggestion);
    void showError(const QString &title, const QString &message);
    void editTissue();
    void updateGridChecks();
    void updateUndoEnabled();
    QString suggestedPath(const QString &suffix) const;

    QMainWindow *m_window;
    Workspace *m_workspace;
    ToolController *m_tools;
    UnsavedChangesGuard *m_guard;
    PathProvider m_paths;
    QAction *m_undo = nullptr;
    QAction *m_redo = nullptr;
    QActionGroup *m_gridGroup = nullptr;
    QString m_lastError;
    QString m_lastStatePath;
};

} // namespace palpate
