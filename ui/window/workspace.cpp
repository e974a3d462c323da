// SPDX-License-Identifier: MIT
#include "ui/window/workspace.h"

#include "core/deform/deformationgrid.h"
#include "core/tf/initialtransferfunction.h"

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
    m_tf = m_volume ? initialTransferFunction(*m_volume) : TransferFunction();
    if (m_volume) {
        m_deformation.setVolume(
            m_volume->geometry(), DeformationGrid::nodeCountsFor(m_volume->geometry(), m_defaultGridNodes));
        m_deformation.setMaterialSource(m_volume, m_tf);
    }
    Q_EMIT volumeChanged(m_volume);
    Q_EMIT transferFunctionChanged(m_tf);
    Q_EMIT deformationReplaced();
}

void Workspace::setTransferFunction(const TransferFunction &tf)
{
    if (tf == m_tf)
        return;
    m_tf = tf;
    // What is air (empty under the TF) and what is bone (the stiffness curve) follow the TF: the nodes are
    // reclassified here, once per TF change (the volume was scanned once per grid), never per grab.
    if (m_volume)
        m_deformation.setMaterialSource(m_volume, m_tf);
    Q_EMIT transferFunctionChanged(m_tf);
}

void Workspace::emitDelta(const DeformationDelta &delta)
{
    if (!delta.isEmpty())
        Q_EMIT deformationChanged(delta.dirtyMin, delta.dirtyMax);
}

DeformationDelta Workspace::grab(
    const glm::dvec3 &materialPointBoxMm, double radiusMm, const glm::dvec3 &dragMm, double influenceMm)
{
    DeformationDelta d = m_deformation.grab(materialPointBoxMm, radiusMm, dragMm, influenceMm);
    emitDelta(d);
    return d;
}

DeformationDelta Workspace::push(const glm::dvec3 &centreBoxMm, double radiusMm, double influenceMm,
    const glm::dvec3 &directionBox, const std::optional<glm::dvec3> &anchorBoxMm)
{
    DeformationDelta d = m_deformation.push(centreBoxMm, radiusMm, influenceMm, directionBox, anchorBoxMm);
    emitDelta(d);
    return d;
}

DeformationDelta Workspace::settle(const std::vector<std::int64_t> &nodes)
{
    DeformationDelta d = m_deformation.settle(nodes);
    emitDelta(d);
    return d;
}

StrokePlayer::Played Workspace::playStroke(const ScriptedStroke &stroke)
{
    StrokePlayer::Played played = StrokePlayer::play(m_deformation, stroke);
    played.delta.hasStroke = false; // the strokes travel separately (StrokeCommand)
    emitDelta(played.delta);
    return played;
}

DeformationDelta Workspace::resetDeformation()
{
    DeformationDelta d = m_deformation.reset();
    emitDelta(d);
    return d;
}

void Workspace::applyDeformationDelta(const DeformationDelta &delta)
{
    m_deformation.apply(delta);
    emitDelta(delta);
}

void Workspace::revertDeformationDelta(const DeformationDelta &delta)
{
    m_deformation.revert(delta);
    emitDelta(delta);
}

void Workspace::setDeformationResolution(const glm::ivec3 &nodes)
{
    m_deformation.setResolution(nodes);
    Q_EMIT deformationReplaced();
}

bool Workspace::setDeformationParams(const ChainMailParams &params)
{
    return m_deformation.setParams(params);
}

bool Workspace::setDeformationState(DeformationState state, QString *error)
{
    if (!m_deformation.setState(std::move(state), error))
        return false;
    Q_EMIT deformationReplaced();
    return true;
}

} // namespace palpate
