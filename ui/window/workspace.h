// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/strokeplayer.h"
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
    static constexpr int kDefaultGridNodes = DeformationGrid::defaultNodes; // longest axis; near-isotropic spacing

    explicit Workspace(QObject *parent = nullptr);

    ConstVolumePtr volume() const { return m_volume; }
    const QString &source() const { return m_source; }
    const LoadOptions &loadOptions() const { return m_loadOptions; }
    // Replaces the volume (a successful load): clears undo history and sets the default transfer function.
    void setVolume(VolumePtr volume, const QString &source, const LoadOptions &options);

    // Nodes along the longest axis of the grid a newly set volume gets (Preferences; kDefaultGridNodes).
    int defaultGridNodes() const { return m_defaultGridNodes; }
    void setDefaultGridNodes(int nodes) { m_defaultGridNodes = nodes; }

    const TransferFunction &transferFunction() const { return m_tf; }
    void setTransferFunction(const TransferFunction &tf);

    // The deformation of the current volume. Views read its field(); every change goes through the calls
    // below so that deformationChanged() reports the dirty node box (uploaded with glTexSubImage3D).
    const DeformationEngine &deformation() const { return m_deformation; }
    DeformationDelta grab(
        const glm::dvec3 &materialPointBoxMm, double radiusMm, const glm::dvec3 &dragMm, double influenceMm = -1.0);
    DeformationDelta push(const glm::dvec3 &centreBoxMm, double radiusMm, double influenceMm = -1.0,
        const glm::dvec3 &directionBox = glm::dvec3(0.0), const std::optional<glm::dvec3> &anchorBoxMm = std::nullopt);
    DeformationDelta settle(const std::vector<std::int64_t> &nodes); // a stroke's relaxation after release
    // A scripted stroke through the engine as the probe tools play it (StrokePlayer); the caller makes it an
    // undo step.
    StrokePlayer::Played playStroke(const ScriptedStroke &stroke);
    DeformationDelta resetDeformation();
    void applyDeformationDelta(const DeformationDelta &delta); // redo
    void revertDeformationDelta(const DeformationDelta &delta); // undo
    // Resamples the field onto another node grid (the whole field changes: deformationReplaced()).
    void setDeformationResolution(const glm::ivec3 &nodes);
    bool setDeformationParams(const ChainMailParams &params);
    // Replaces the whole deformation (a loaded state); refused with *error when it was made for another volume.
    bool setDeformationState(DeformationState state, QString *error);

    QUndoStack *undoStack() { return &m_undo; }
    bool hasUnsavedChanges() const { return !m_undo.isClean(); }
    void markSaved() { m_undo.setClean(); }

Q_SIGNALS:
    void volumeChanged(palpate::ConstVolumePtr volume);
    void transferFunctionChanged(const palpate::TransferFunction &tf);
    void unsavedChangesChanged(bool unsaved);
    // Nodes in [nodeMin, nodeMax] (inclusive) changed.
    void deformationChanged(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax);
    // The field was replaced (new volume, resolution, loaded state): re-read all of it.
    void deformationReplaced();

private:
    VolumePtr m_volume;
    QString m_source;
    LoadOptions m_loadOptions;
    void emitDelta(const DeformationDelta &delta);

    int m_defaultGridNodes = kDefaultGridNodes;
    TransferFunction m_tf;
    DeformationEngine m_deformation;
    QUndoStack m_undo;
};

} // namespace palpate
