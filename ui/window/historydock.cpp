// SPDX-License-Identifier: MIT
#include "ui/window/historydock.h"

#include <QUndoView>

namespace palpate {

HistoryDock::HistoryDock(QUndoStack *stack, QWidget *parent)
    : QDockWidget(tr("History"), parent), m_view(new QUndoView(stack, this))
{
    setObjectName(QStringLiteral("historyDock"));
    m_view->setObjectName(QStringLiteral("historyView"));
    m_view->setEmptyLabel(tr("Opened volume"));
    setWidget(m_view);
}

} // namespace palpate
