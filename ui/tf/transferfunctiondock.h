// SPDX-License-Identifier: MIT
#pragma once

#include "core/histogram.h"
#include "core/tf/transferfunction.h"

#include <QDockWidget>
#include <QElapsedTimer>
#include <QTimer>

class QCheckBox;
class QComboBox;
class QLabel;
class QTableView;
class QUndoStack;

namespace palpate {

class TfCurveEditor;
class TfPointModel;

// The transfer-function dock (objectName "transferFunctionDock"): preset combo box, load/save buttons,
// the curve editor over the volume's histogram and the table of control points, all editing one
// TfPointModel whose edits go onto the shared undo stack. transferFunctionChanged() follows every change,
// at most once per kThrottleMs during a drag and always once when the drag ends.
//
// Child objectNames: tfPresetCombo, tfLoadButton, tfSaveButton, tfLogScaleCheck, tfStiffnessCheck,
// tfZoomDataButton, tfFitButton, tfSplitter, tfCurveEditor, tfPointTable, tfRemovePointAction,
// tfStatusLabel; a colour cell opens a QColorDialog "tfColorDialog", number cells a "tfNumberEditor".
class TransferFunctionDock : public QDockWidget
{
    Q_OBJECT

public:
    static constexpr int kThrottleMs = 30;

    explicit TransferFunctionDock(QUndoStack *undoStack, QWidget *parent = nullptr);
    ~TransferFunctionDock() override;

    const TransferFunction &transferFunction() const;
    TfPointModel *model() const { return m_model; }
    TfCurveEditor *editor() const { return m_editor; }
    QTableView *table() const { return m_table; }

    // Undoable: a preset (TfPresets id; "automatic" uses the histogram) or a TF file. On failure the TF
    // is unchanged, *error says why, and the dock's status line shows it.
    bool applyPreset(const QString &id, QString *error = nullptr);
    bool loadFromFile(const QString &path, QString *error = nullptr);
    bool saveToFile(const QString &path, QString *error = nullptr);

public Q_SLOTS:
    // Replaces the TF without an undo entry (e.g. the default ramp of a newly loaded volume).
    void setTransferFunction(const palpate::TransferFunction &tf);
    // The histogram behind the curve and the volume's value range [lo, hi]; the editor zooms to it.
    void setVolumeHistogram(const palpate::Histogram &histogram, double lo, double hi);

Q_SIGNALS:
    void transferFunctionChanged(const palpate::TransferFunction &tf);

private:
    QWidget *buildControls();
    void onModelChanged();
    void emitNow();
    void showStatus(const QString &text, bool isError);
    void chooseLoadFile();
    void chooseSaveFile();
    void onPresetActivated(int index);
    void showMatchingPreset();
    void onEditorSelection(int index);
    void onTableCurrentRow(const QModelIndex &current);
    void removeTableSelection();

    TfPointModel *m_model;
    TfCurveEditor *m_editor = nullptr;
    QTableView *m_table = nullptr;
    QComboBox *m_presets = nullptr;
    QCheckBox *m_logScale = nullptr;
    QCheckBox *m_stiffness = nullptr;
    QLabel *m_status = nullptr;
    Histogram m_histogram;
    QTimer m_throttle;
    QElapsedTimer m_sinceEmit;
};

} // namespace palpate
