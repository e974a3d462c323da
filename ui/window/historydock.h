// SPDX-License-Identifier: MIT
#pragma once

#include <QDockWidget>

class QUndoStack;
class QUndoView;

namespace palpate {

// History: the workspace's undo stack as a list (QUndoView); clicking an entry undoes or redoes up to it.
class HistoryDock : public QDockWidget
{
    Q_OBJECT
public:
    HistoryDock(QUndoStack *stack, QWidget *parent = nullptr);
    QUndoView *view() const { return m_view; }

private:
    QUndoView *m_view;
};

} // namespace palpate
