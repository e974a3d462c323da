// SPDX-License-Identifier: MIT
#include "ui/deform/deformationactions.h"

#include "core/deform/deformationexport.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/deformationstatefile.h"
#include "core/deform/inversedisplacement.h"
#include "core/deform/strokeplayer.h"
#include "core/deform/strokescript.h"
#include "ui/deform/deformgridresolutioncommand.h"
#include "ui/deform/deformparamscommand.h"
#include "ui/deform/deformresetcommand.h"
#include "ui/deform/deformstrokecommand.h"
#include "ui/deform/tissuedialog.h"
#include "ui/tools/toolcontroller.h"
#include "ui/window/unsavedchangesguard.h"
#include "ui/window/workspace.h"

#include <QAction>
#include <QActionGroup>
#include <QApplication>
#include <QCheckBox>
#include <QDialog>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QMainWindow>
#include <QMenu>
#include <QMenuBar>
#include <QMessageBox>
#include <QSaveFile>
#include <QSpinBox>
#include <QStatusBar>

namespace palpate {

DeformationActions::DeformationActions(QMainWindow *window, Workspace *workspace, ToolController *tools)
    : QObject(window), m_window(window), m_workspace(workspace), m_tools(tools),
      m_guard(new UnsavedChangesGuard(window, workspace, [this] { return saveStateInteractively(); }))
{
    setObjectName(QStringLiteral("deformationActions"));
    QUndoStack *stack = m_workspace->undoStack();
    m_undo = stack->createUndoAction(this, tr("&Undo"));
    m_undo->setObjectName(QStringLiteral("actionUndo"));
    m_undo->setShortcuts({ QKeySequence(Qt::CTRL | Qt::Key_Z) });
    m_redo = stack->createRedoAction(this, tr("&Redo"));
    m_redo->setObjectName(QStringLiteral("actionRedo"));
    m_redo->setShortcuts({ QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_Z), QKeySequence(Qt::CTRL | Qt::Key_Y) });
    // An undo in the middle of a stroke would write old values under the stroke's live deltas.
    connect(m_tools, &ToolController::strokeActiveChanged, this, &DeformationActions::updateUndoEnabled);
    connect(m_workspace, &Workspace::deformationReplaced, this, &DeformationActions::updateGridChecks);
    connect(m_workspace, &Workspace::volumeChanged, this, [this] { m_lastStatePath.clear(); });
}

void DeformationActions::updateUndoEnabled()
{
    const bool stroke = m_tools->strokeActive();
    QUndoStack *stack = m_workspace->undoStack();
    m_undo->setEnabled(!stroke && stack->canUndo());
    m_redo->setEnabled(!stroke && stack->canRedo());
}

void DeformationActions::addFileActions(QMenu *file)
{
    file->addSeparator();
    QAction *save = file->addAction(tr("&Save Deformation State…"), this, [this] { saveStateInteractively(); });
    save->setObjectName(QStringLiteral("actionSaveDeformation"));
    save->setShortcut(QKeySequence::Save);
    QAction *load = file->addAction(tr("&Load Deformation State…"), this, [this] { loadStateInteractively(); });
    load->setObjectName(QStringLiteral("actionLoadDeformation"));
    load->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_L));
    QAction *exp = file->addAction(
        tr("&Export Displacement Field (ITK / Slicer)…"), this, [this] { exportFieldInteractively(); });
    exp->setObjectName(QStringLiteral("actionExportDisplacement"));
    exp->setShortcut(QKeySequence(Qt::CTRL | Qt::Key_E));
}

QMenu *DeformationActions::addEditMenu(QMenuBar *bar)
{
    QMenu *edit = bar->addMenu(tr("&Edit"));
    edit->setObjectName(QStringLiteral("editMenu"));
    edit->addAction(m_undo);
    edit->addAction(m_redo);
    return edit;
}

QMenu *DeformationActions::addDeformationMenu(QMenuBar *bar)
{
    QMenu *menu = bar->addMenu(tr("&Deformation"));
    menu->setObjectName(QStringLiteral("deformationMenu"));
    for (ToolController::Tool t :
        { ToolController::Tool::Rotate, ToolController::Tool::Grab, ToolController::Tool::Push })
        menu->addAction(m_tools->toolAction(t));
    menu->addAction(m_tools->radiusSmallerAction());
    menu->addAction(m_tools->radiusLargerAction());
    menu->addSeparator();

    QMenu *grid = menu->addMenu(tr("&Grid Resolution"));
    grid->setObjectName(QStringLiteral("gridResolutionMenu"));
    m_gridGroup = new QActionGroup(this);
    for (int target : gridTargets) {
        QAction *a = grid->addAction(tr("%1 nodes on the longest axis").arg(target));
        a->setObjectName(QStringLiteral("actionGrid_%1").arg(target));
        a->setCheckable(true);
        a->setData(target);
        m_gridGroup->addAction(a);
        connect(a, &QAction::triggered, this, [this, target] {
            setGridTarget(target);
            updateGridChecks();
        });
    }
    updateGridChecks();

    QAction *reset = menu->addAction(tr("&Reset Deformation"), this, &DeformationActions::resetDeformation);
    reset->setObjectName(QStringLiteral("actionResetDeformation"));
    reset->setShortcut(QKeySequence(Qt::CTRL | Qt::SHIFT | Qt::Key_R));
    QAction *tissue = menu->addAction(tr("&Tissue…"), this, &DeformationActions::editTissue);
    tissue->setObjectName(QStringLiteral("actionTissue"));
    menu->addSeparator();
    QAction *exportStrokesAction
        = menu->addAction(tr("&Export Strokes…"), this, [this] { exportStrokesInteractively(); });
    exportStrokesAction->setObjectName(QStringLiteral("actionExportStrokes"));
    QAction *replay = menu->addAction(tr("Re&play Strokes…"), this, [this] { replayStrokesInteractively(); });
    replay->setObjectName(QStringLiteral("actionReplayStrokes"));
    return menu;
}

void DeformationActions::updateGridChecks()
{
    if (!m_gridGroup)
        return;
    const ConstVolumePtr v = m_workspace->volume();
    for (QAction *a : m_gridGroup->actions())
        a->setChecked(v
            && DeformationGrid::nodeCountsFor(v->geometry(), a->data().toInt()) == m_workspace->deformation().nodes());
}

bool DeformationActions::setGridTarget(int target)
{
    const ConstVolumePtr v = m_workspace->volume();
    if (!v || m_tools->strokeActive())
        return false;
    const glm::ivec3 nodes = DeformationGrid::nodeCountsFor(v->geometry(), target);
    if (nodes == m_workspace->deformation().nodes())
        return false;
    m_workspace->undoStack()->push(new GridResolutionCommand(m_workspace, nodes));
    return true;
}

void DeformationActions::resetDeformation()
{
    if (!m_workspace->volume() || m_workspace->deformation().field().isZero() || m_tools->strokeActive())
        return;
    m_workspace->undoStack()->push(new ResetDeformationCommand(m_workspace));
}

QString DeformationActions::suggestedPath(const QString &suffix) const
{
    const QString source = m_workspace->source();
    if (source.isEmpty() || source.startsWith(u"phantom:"))
        return QStringLiteral("deformation") + suffix;
    const QFileInfo fi(source);
    return fi.absoluteDir().filePath(fi.completeBaseName() + QStringLiteral("-deformation") + suffix);
}

QString DeformationActions::askPath(PathKind kind, const QString &suggestion)
{
    if (m_paths)
        return m_paths(kind, suggestion);
    switch (kind) {
    case PathKind::SaveState:
        return QFileDialog::getSaveFileName(
            m_window, tr("Save Deformation State"), suggestion, tr("Deformation state (*.nrrd)"));
    case PathKind::LoadState:
        return QFileDialog::getOpenFileName(
            m_window, tr("Load Deformation State"), suggestion, tr("Deformation state (*.nrrd);;All files (*)"));
    case PathKind::Export:
        return QFileDialog::getSaveFileName(m_window, tr("Export Displacement Field"), suggestion,
            tr("NRRD (*.nrrd);;MetaImage (*.mha);;NIfTI (*.nii.gz)"));
    case PathKind::ExportStrokes:
        return QFileDialog::getSaveFileName(m_window, tr("Export Strokes"), suggestion, tr("Strokes (*.json)"));
    case PathKind::ReplayStrokes:
        return QFileDialog::getOpenFileName(
            m_window, tr("Replay Strokes"), suggestion, tr("Strokes (*.json);;All files (*)"));
    }
    return {};
}

void DeformationActions::showError(const QString &title, const QString &message)
{
    QMessageBox box(QMessageBox::Warning, title, tr("The current deformation is kept."), QMessageBox::Ok, m_window);
    box.setObjectName(QStringLiteral("deformationErrorBox"));
    box.setInformativeText(message);
    box.exec();
}

bool DeformationActions::saveState(const QString &path)
{
    if (!m_workspace->volume()) {
        m_lastError = tr("There is no volume, so there is no deformation to save.");
        return false;
    }
    QString error;
    if (!DeformationStateFile::save(path, m_workspace->deformation().state(), &error)) {
        m_lastError = error;
        return false;
    }
    m_lastError.clear();
    m_lastStatePath = path;
    m_workspace->markSaved();
    return true;
}

bool DeformationActions::loadState(const QString &path)
{
    if (!m_workspace->volume()) {
        m_lastError = tr("Open the volume the deformation was made for first.");
        return false;
    }
    if (m_tools->strokeActive()) {
        m_lastError = tr("Finish the stroke first.");
        return false;
    }
    QString error;
    std::optional<DeformationState> state = DeformationStateFile::load(path, &error);
    if (!state) {
        m_lastError = error;
        return false;
    }
    // The command keeps the state before; applying it now checks the fit (refused: nothing changes).
    auto *cmd = new GridResolutionCommand(m_workspace, *state, tr("Load %1").arg(QFileInfo(path).fileName()));
    if (!m_workspace->setDeformationState(std::move(*state), &error)) {
        delete cmd;
        m_lastError = tr("%1: %2").arg(path, error);
        return false;
    }
    cmd->setAlreadyApplied();
    m_workspace->undoStack()->push(cmd);
    m_workspace->markSaved(); // what is shown is what the file holds
    m_lastStatePath = path;
    m_lastError.clear();
    return true;
}

bool DeformationActions::exportField(const QString &path)
{
    const ConstVolumePtr v = m_workspace->volume();
    if (!v) {
        m_lastError = tr("There is no volume, so there is no displacement field to export.");
        return false;
    }
    if (!DeformationExport::formatForPath(path)) {
        m_lastError = tr("%1: the file name must end in .nrrd, .mha or .nii.gz").arg(path);
        return false;
    }
    QApplication::setOverrideCursor(Qt::WaitCursor);
    const InverseDisplacement inv = InverseDisplacement::compute(
        m_workspace->deformation().field(), v->geometry(), InverseDisplacement::defaultDims(v->geometry()));
    QString error;
    const bool ok = DeformationExport::write(path, inv, &error);
    QApplication::restoreOverrideCursor();
    m_lastError = ok ? QString() : error;
    return ok;
}

bool DeformationActions::saveStateInteractively()
{
    const QString path = askPath(
        PathKind::SaveState, m_lastStatePath.isEmpty() ? suggestedPath(QStringLiteral(".nrrd")) : m_lastStatePath);
    if (path.isEmpty())
        return false;
    if (!saveState(path)) {
        showError(tr("Cannot save the deformation"), m_lastError);
        return false;
    }
    m_window->statusBar()->showMessage(tr("Deformation saved to %1").arg(path), 4000);
    return true;
}

bool DeformationActions::loadStateInteractively()
{
    if (!m_guard->confirm(tr("load another deformation state")))
        return false;
    const QString path = askPath(
        PathKind::LoadState, m_lastStatePath.isEmpty() ? suggestedPath(QStringLiteral(".nrrd")) : m_lastStatePath);
    if (path.isEmpty())
        return false;
    if (!loadState(path)) {
        showError(tr("Cannot load the deformation"), m_lastError);
        return false;
    }
    return true;
}

bool DeformationActions::exportFieldInteractively()
{
    const QString path = askPath(PathKind::Export, suggestedPath(QStringLiteral("-itk.nrrd")));
    if (path.isEmpty())
        return false;
    if (!exportField(path)) {
        showError(tr("Cannot export the displacement field"), m_lastError);
        return false;
    }
    m_window->statusBar()->showMessage(tr("Displacement field exported to %1").arg(path), 4000);
    return true;
}

bool DeformationActions::exportStrokes(const QString &path)
{
    const ConstVolumePtr v = m_workspace->volume();
    if (!v) {
        m_lastError = tr("There is no volume, so there are no strokes to export.");
        return false;
    }
    QSaveFile file(path);
    const QByteArray json
        = StrokeScript::write(StrokeScript::fromLog(m_workspace->deformation().strokes(), v->geometry()));
    if (!file.open(QIODevice::WriteOnly) || file.write(json) != json.size() || !file.commit()) {
        m_lastError = tr("%1: %2").arg(path, file.errorString());
        return false;
    }
    return true;
}

bool DeformationActions::replayStrokes(const QString &path)
{
    const ConstVolumePtr v = m_workspace->volume();
    if (!v) {
        m_lastError = tr("There is no volume to replay strokes on.");
        return false;
    }
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly)) {
        m_lastError = tr("%1: %2").arg(path, file.errorString());
        return false;
    }
    QString error;
    const auto strokes = StrokeScript::parse(file.readAll(), v->geometry(), &error);
    if (!strokes) {
        m_lastError = tr("%1: %2").arg(path, error); // checked whole before any is played: nothing changed
        return false;
    }
    for (std::size_t i = 0; i < strokes->size(); ++i) {
        const StrokePlayer::Played played = m_workspace->playStroke((*strokes)[i]);
        if (played.delta.isEmpty() && played.strokes.empty())
            continue;
        m_workspace->undoStack()->push(new StrokeCommand(m_workspace, played.delta, played.strokes,
            tr("Replayed stroke %1 (%2)").arg(i + 1).arg(QFileInfo(path).fileName())));
    }
    return true;
}

bool DeformationActions::exportStrokesInteractively()
{
    const QString path = askPath(PathKind::ExportStrokes, suggestedPath(QStringLiteral("-strokes.json")));
    if (path.isEmpty())
        return false;
    if (!exportStrokes(path)) {
        showError(tr("Cannot export the strokes"), m_lastError);
        return false;
    }
    m_window->statusBar()->showMessage(tr("Strokes exported to %1").arg(path), 4000);
    return true;
}

bool DeformationActions::replayStrokesInteractively()
{
    const QString path = askPath(PathKind::ReplayStrokes, suggestedPath(QStringLiteral("-strokes.json")));
    if (path.isEmpty())
        return false;
    if (!replayStrokes(path)) {
        showError(tr("Cannot replay the strokes"), m_lastError);
        return false;
    }
    return true;
}

void DeformationActions::editTissue()
{
    const ChainMailParams before = m_workspace->deformation().params();
    TissueDialog dialog(before, m_window);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const ChainMailParams after = dialog.params();
    if (after == before)
        return;
    if (!after.isValid() || !after.isInvertible()) {
        showError(tr("Tissue"), tr("These limits are out of range."));
        return;
    }
    m_workspace->undoStack()->push(new DeformParamsCommand(m_workspace, before, after));
}

} // namespace palpate
