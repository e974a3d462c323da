// SPDX-License-Identifier: MIT
#pragma once

#include <QString>
#include <QStringList>

namespace palpate {

class MainWindow;

// A hidden test hook: when PALPATE_TEST_SCRIPT names a file, the app runs its lines once the event loop has
// started, so that a test can drive the real executable (and then kill it) without synthesising mouse drags.
// One command per line, '#' starts a comment, points and vectors in box mm (DeformationGrid):
//   grab X Y Z RADIUS DX DY DZ   one stroke: Workspace::grab, pushed on the undo stack as the probe tool does
//   push X Y Z RADIUS            one push stroke
//   undo | redo                  the undo stack
//   tf FILE                      load a transfer function (JSON) into the workspace
//   save-state FILE              DeformationStateFile::save of the workspace's deformation
//   touch FILE                   write FILE (tells a waiting test the lines before it are done)
//   quit                         close the window (a clean exit)
// A line that fails is reported on stderr and the script stops.
class RecoveryTestScript
{
public:
    static void runFromEnvironment(MainWindow *window);
    // Runs the lines now; returns false with the failing line in *error.
    static bool run(MainWindow *window, const QStringList &lines, QString *error);
};

} // namespace palpate
