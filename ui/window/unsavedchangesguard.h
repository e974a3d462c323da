// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>

#include <functional>

class QWidget;

namespace palpate {

class Workspace;

// Asks before unsaved work is thrown away (closing the window, opening another volume, loading a state):
// Save / Discard / Cancel. Unsaved means the workspace's undo stack is not at its clean index, which a save
// sets; the window title shows the same thing with [*].
class UnsavedChangesGuard : public QObject
{
    Q_OBJECT
public:
    // save: saves the deformation state (asking for a path), true when it was saved.
    UnsavedChangesGuard(QWidget *window, Workspace *workspace, std::function<bool()> save);

    // True when it is fine to go on: nothing unsaved, or the user saved or chose to discard. `what` names the
    // action ("close the window") for the question.
    bool confirm(const QString &what);

    int promptCount() const { return m_prompts; } // how often it asked (tests)

private:
    QWidget *m_window;
    Workspace *m_workspace;
    std::function<bool()> m_save;
    int m_prompts = 0;
};

} // namespace palpate
