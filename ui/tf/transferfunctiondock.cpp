// SPDX-License-Identifier: MIT
#include "ui/tf/transferfunctiondock.h"

#include "core/tf/tfpresets.h"
#include "ui/tf/tfcolordelegate.h"
#include "ui/tf/tfcurveeditor.h"
#include "ui/tf/tfnumberdelegate.h"
#include "ui/tf/tfpointmodel.h"

#include <QAction>
#include <QCheckBox>
#include <QComboBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QHBoxLayout>
#include <QHeaderView>
#include <QLabel>
#include <QLoggingCategory>
#include <QMessageBox>
#include <QPushButton>
#include <QSplitter>
#include <QTableView>
#include <QUndoStack>
#include <QVBoxLayout>

namespace palpate {

namespace {
Q_LOGGING_CATEGORY(lcTfDock, "palpate.ui.tf")
const QString kFileFilter = QObject::tr("Transfer functions (*.json);;All files (*)");
} // namespace

TransferFunctionDock::TransferFunctionDock(QUndoStack *undoStack, QWidget *parent)
    : QDockWidget(tr("Transfer function"), parent), m_model(new TfPointModel(undoStack, this))
{
    setObjectName(QStringLiteral("transferFunctionDock"));
    m_throttle.setSingleShot(true);
    connect(&m_throttle, &QTimer::timeout, this, &TransferFunctionDock::emitNow);
    connect(m_model, &TfPointModel::transferFunctionChanged, this, &TransferFunctionDock::onModelChanged);
    connect(m_model, &TfPointModel::interactionFinished, this, &TransferFunctionDock::emitNow);
    setWidget(buildControls());
}

TransferFunctionDock::~TransferFunctionDock()
{
    // QWidget's destructor hides the dock, which moves focus out of an open cell editor and commits it;
    // by then our members are gone. Drop such late edits and stop listening to the model.
    m_model->setEditsEnabled(false);
    disconnect(m_model, nullptr, this, nullptr);
    m_throttle.stop();
}

QWidget *TransferFunctionDock::buildControls()
{
    auto *content = new QWidget(this);
    auto *layout = new QVBoxLayout(content);
    layout->setContentsMargins(4, 4, 4, 4);

    auto *top = new QHBoxLayout;
    m_presets = new QComboBox(content);
    m_presets->setObjectName(QStringLiteral("tfPresetCombo"));
    m_presets->setToolTip(tr("Transfer-function preset"));
    m_presets->setPlaceholderText(tr("Custom")); // shown when the curve is no preset's (showMatchingPreset)
    for (const TfPresetInfo &p : TfPresets::list()) {
        m_presets->addItem(p.name, p.id);
        m_presets->setItemData(m_presets->count() - 1, p.description, Qt::ToolTipRole);
    }
    connect(m_presets, &QComboBox::activated, this, &TransferFunctionDock::onPresetActivated);
    auto *load = new QPushButton(tr("Load…"), content);
    load->setObjectName(QStringLiteral("tfLoadButton"));
    connect(load, &QPushButton::clicked, this, &TransferFunctionDock::chooseLoadFile);
    auto *save = new QPushButton(tr("Save…"), content);
    save->setObjectName(QStringLiteral("tfSaveButton"));
    connect(save, &QPushButton::clicked, this, &TransferFunctionDock::chooseSaveFile);
    top->addWidget(m_presets, 1);
    top->addWidget(load);
    top->addWidget(save);
    layout->addLayout(top);

    m_editor = new TfCurveEditor(m_model, content);
    auto *view = new QHBoxLayout;
    m_logScale = new QCheckBox(tr("Log histogram"), content);
    m_logScale->setObjectName(QStringLiteral("tfLogScaleCheck"));
    m_logScale->setChecked(m_editor->logScale());
    connect(m_logScale, &QCheckBox::toggled, m_editor, &TfCurveEditor::setLogScale);
    m_stiffness = new QCheckBox(tr("Stiffness"), content);
    m_stiffness->setObjectName(QStringLiteral("tfStiffnessCheck"));
    m_stiffness->setToolTip(tr("Show and edit the stiffness curve (0 soft .. 1 rigid) that the deformation uses"));
    connect(m_stiffness, &QCheckBox::toggled, m_editor, &TfCurveEditor::setStiffnessEditing);
    connect(m_editor, &TfCurveEditor::stiffnessEditingChanged, m_stiffness, &QCheckBox::setChecked);
    auto *zoomData = new QPushButton(tr("Data range"), content);
    zoomData->setObjectName(QStringLiteral("tfZoomDataButton"));
    zoomData->setToolTip(tr("Zoom the value axis to the volume's data range"));
    connect(zoomData, &QPushButton::clicked, m_editor, &TfCurveEditor::zoomToDataRange);
    auto *fit = new QPushButton(tr("Fit curve"), content);
    fit->setObjectName(QStringLiteral("tfFitButton"));
    fit->setToolTip(tr("Zoom out to show every control point"));
    connect(fit, &QPushButton::clicked, m_editor, &TfCurveEditor::fitToCurve);
    view->addWidget(m_logScale);
    view->addWidget(m_stiffness);
    view->addStretch(1);
    view->addWidget(zoomData);
    view->addWidget(fit);
    layout->addLayout(view);

    m_table = new QTableView(content);
    m_table->setObjectName(QStringLiteral("tfPointTable"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::SingleSelection);
    m_table->setEditTriggers(
        QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed | QAbstractItemView::AnyKeyPressed);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->setItemDelegateForColumn(TfPointModel::ValueColumn, new TfNumberDelegate(-1e12, 1e12, 3, 1.0, m_table));
    m_table->setItemDelegateForColumn(TfPointModel::OpacityColumn, new TfNumberDelegate(0.0, 1.0, 4, 0.01, m_table));
    m_table->setItemDelegateForColumn(TfPointModel::ColorColumn, new TfColorDelegate(m_table));
    auto *remove = new QAction(tr("Remove point"), m_table);
    remove->setObjectName(QStringLiteral("tfRemovePointAction"));
    remove->setShortcut(QKeySequence::Delete);
    remove->setShortcutContext(Qt::WidgetShortcut);
    connect(remove, &QAction::triggered, this, &TransferFunctionDock::removeTableSelection);
    m_table->addAction(remove);
    m_table->setContextMenuPolicy(Qt::ActionsContextMenu);

    connect(m_editor, &TfCurveEditor::selectedPointChanged, this, &TransferFunctionDock::onEditorSelection);
    connect(m_editor, &TfCurveEditor::colorEditRequested, this, [this](int row) {
        m_table->setFocus();
        m_table->edit(m_model->index(row, TfPointModel::ColorColumn));
    });
    connect(m_table->selectionModel(), &QItemSelectionModel::currentRowChanged, this,
        &TransferFunctionDock::onTableCurrentRow);

    auto *splitter = new QSplitter(Qt::Vertical, content);
    splitter->setObjectName(QStringLiteral("tfSplitter"));
    splitter->addWidget(m_editor);
    splitter->addWidget(m_table);
    splitter->setStretchFactor(0, 3);
    splitter->setStretchFactor(1, 2);
    layout->addWidget(splitter, 1);

    m_status = new QLabel(content);
    m_status->setObjectName(QStringLiteral("tfStatusLabel"));
    m_status->setWordWrap(true);
    m_status->hide();
    layout->addWidget(m_status);
    return content;
}

const TransferFunction &TransferFunctionDock::transferFunction() const
{
    return m_model->transferFunction();
}

void TransferFunctionDock::setTransferFunction(const TransferFunction &tf)
{
    m_model->setTransferFunction(tf);
}

void TransferFunctionDock::setVolumeHistogram(const Histogram &histogram, double lo, double hi)
{
    m_histogram = histogram;
    m_editor->setHistogram(histogram, lo, hi);
    showMatchingPreset();
}

// The combo names the preset whose curve the TF has (a volume opens with its own, a DICOM window, CT soft tissue
// or the automatic ramp: initialTransferFunction), else says "Custom". Presets that follow the histogram are
// compared as made for this volume's.
void TransferFunctionDock::showMatchingPreset()
{
    const std::vector<TfPoint> &points = m_model->transferFunction().points();
    int match = -1;
    for (int i = 0; i < m_presets->count() && match < 0; ++i)
        if (const auto tf = TfPresets::load(m_presets->itemData(i).toString(), m_histogram);
            tf && tf->points() == points)
            match = i;
    m_presets->setCurrentIndex(match);
}

bool TransferFunctionDock::applyPreset(const QString &id, QString *error)
{
    QString reason;
    const auto tf = TfPresets::load(id, m_histogram, &reason);
    if (!tf) {
        showStatus(reason, true);
        if (error)
            *error = reason;
        return false;
    }
    const int index = m_presets->findData(id);
    if (index >= 0)
        m_presets->setCurrentIndex(index);
    m_model->applyEdit(*tf, tr("Apply transfer function preset %1").arg(index >= 0 ? m_presets->itemText(index) : id));
    showStatus(QString(), false);
    return true;
}

bool TransferFunctionDock::loadFromFile(const QString &path, QString *error)
{
    QString reason;
    const auto tf = TransferFunction::loadFromFile(path, &reason);
    if (!tf) {
        showStatus(reason, true);
        if (error)
            *error = reason;
        return false;
    }
    m_model->applyEdit(*tf, tr("Load transfer function %1").arg(QFileInfo(path).fileName()));
    showStatus(tr("Loaded %1").arg(QFileInfo(path).fileName()), false);
    return true;
}

bool TransferFunctionDock::saveToFile(const QString &path, QString *error)
{
    QString reason;
    if (!m_model->transferFunction().saveToFile(path, &reason)) {
        showStatus(reason, true);
        if (error)
            *error = reason;
        return false;
    }
    showStatus(tr("Saved %1").arg(QFileInfo(path).fileName()), false);
    return true;
}

// Live but bounded: a drag emits at most once per kThrottleMs (the renderer re-bakes and re-uploads the
// lookup table per signal), any other change emits at once.
void TransferFunctionDock::onModelChanged()
{
    if (!m_model->isInteracting()) {
        emitNow();
        return;
    }
    const qint64 elapsed = m_sinceEmit.isValid() ? m_sinceEmit.elapsed() : kThrottleMs;
    if (elapsed >= kThrottleMs)
        emitNow();
    else if (!m_throttle.isActive())
        m_throttle.start(int(kThrottleMs - elapsed));
}

void TransferFunctionDock::emitNow()
{
    m_throttle.stop();
    m_sinceEmit.start();
    if (!m_model->isInteracting())
        showMatchingPreset();
    Q_EMIT transferFunctionChanged(m_model->transferFunction());
}

void TransferFunctionDock::showStatus(const QString &text, bool isError)
{
    if (isError)
        qCWarning(lcTfDock).noquote() << text;
    m_status->setText(text);
    m_status->setStyleSheet(isError ? QStringLiteral("color: #b00020;") : QString());
    m_status->setVisible(!text.isEmpty());
}

void TransferFunctionDock::chooseLoadFile()
{
    const QString path = QFileDialog::getOpenFileName(this, tr("Load transfer function"), QString(), kFileFilter);
    if (path.isEmpty())
        return;
    QString error;
    if (!loadFromFile(path, &error))
        QMessageBox::warning(
            this, tr("Load transfer function"), tr("The transfer function was not changed.\n\n%1").arg(error));
}

void TransferFunctionDock::chooseSaveFile()
{
    QString path = QFileDialog::getSaveFileName(this, tr("Save transfer function"), QString(), kFileFilter);
    if (path.isEmpty())
        return;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".json");
    QString error;
    if (!saveToFile(path, &error))
        QMessageBox::warning(this, tr("Save transfer function"), error);
}

void TransferFunctionDock::onPresetActivated(int index)
{
    applyPreset(m_presets->itemData(index).toString());
}

void TransferFunctionDock::onEditorSelection(int index)
{
    if (m_editor->stiffnessEditing())
        return;
    if (index < 0)
        m_table->selectionModel()->clearSelection();
    else
        m_table->selectionModel()->setCurrentIndex(
            m_model->index(index, 0), QItemSelectionModel::ClearAndSelect | QItemSelectionModel::Rows);
}

void TransferFunctionDock::onTableCurrentRow(const QModelIndex &current)
{
    if (!m_editor->stiffnessEditing())
        m_editor->setSelectedPoint(current.isValid() ? current.row() : -1);
}

void TransferFunctionDock::removeTableSelection()
{
    const QModelIndex current = m_table->currentIndex();
    if (current.isValid())
        m_model->removeRows(current.row(), 1);
}

} // namespace palpate
