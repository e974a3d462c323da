// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/nodedelta.h"

#include <QPointer>
#include <QUndoCommand>

#include <vector>

namespace palpate {

class Workspace;

// One probe stroke (press to release) as one undo step. It holds the stroke's composed sparse delta (per node
// the value before the stroke and after it; DeformDeltaComposer) and the strokes the engine logged, never a
// copy of the field. It is pushed after the stroke has been applied live, so its first redo() does nothing.
class StrokeCommand : public QUndoCommand
{
public:
    StrokeCommand(Workspace *workspace, DeformationDelta delta, std::vector<Stroke> strokes, const QString &text,
        QUndoCommand *parent = nullptr);

    void undo() override;
    void redo() override;
    int id() const override { return -1; } // never merged: one stroke, one step

    const DeformationDelta &delta() const { return m_delta; }
    const std::vector<Stroke> &strokes() const { return m_strokes; }

private:
    QPointer<Workspace> m_workspace; // the stack is the workspace's; guard anyway for teardown order
    DeformationDelta m_delta; // hasStroke false: the strokes go separately
    std::vector<Stroke> m_strokes;
    bool m_applied = true;
};

} // namespace palpate
