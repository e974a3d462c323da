// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/loadoptions.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <QObject>
#include <QString>
#include <QUndoStack>

namespace palpate {

// Everything the user is working on — the volume and where it came from, the transfer function, and the
// undo stack — so that views, docks and commands observe one object instead of each other.
class Workspace : public QObject
{
    Q_OBJECT
public:
    explicit Workspace(QObject *parent = nullptr);

    ConstVolumePtr volume() const { return m_volume; }
    const QString &source() const { return m_source; }
    const LoadOptions &loadOptions() const { return m_loadOptions; }
    // Replaces the volume (a successful load): clears undo history and sets the default transfer function.
    void setVolume(VolumePtr volume, const QString &source, const LoadOptions &options);

    const TransferFunction &transferFunction() const { return m_tf; }
    void setTransferFunction(const TransferFunction &tf);

    QUndoStack *undoStack() { return &m_undo; }
    bool hasUnsavedChanges() const { return !m_undo.isClean(); }
    void markSaved() { m_undo.setClean(); }

Q_SIGNALS:
    void volumeChanged(palpate::ConstVolumePtr volume);
    void transferFunctionChanged(const palpate::TransferFunction &tf);
    void unsavedChangesChanged(bool unsaved);

private:
    VolumePtr m_volume;
    QString m_source;
    LoadOptions m_loadOptions;
    TransferFunction m_tf;
    QUndoStack m_undo;
};

} // namespace palpate
