// SPDX-License-Identifier: MIT
#include "ui/workspace.h"

namespace palpate {

Workspace::Workspace(QObject *parent) : QObject(parent)
{
    m_undo.setObjectName(QStringLiteral("undoStack"));
    connect(&m_undo, &QUndoStack::cleanChanged, this, [this](bool clean) { Q_EMIT unsavedChangesChanged(!clean); });
}

void Workspace::setVolume(VolumePtr volume, const QString &source, const LoadOptions &options)
{
    m_volume = std::move(volume);
    m_source = source;
    m_loadOptions = options;
    m_undo.clear();
    m_tf = m_volume ? TransferFunction::defaultRamp(m_volume->histogram()) : TransferFunction();
    Q_EMIT volumeChanged(m_volume);
    Q_EMIT transferFunctionChanged(m_tf);
}

void Workspace::setTransferFunction(const TransferFunction &tf)
{
    if (tf == m_tf)
        return;
    m_tf = tf;
    Q_EMIT transferFunctionChanged(m_tf);
}

} // namespace palpate
