// SPDX-License-Identifier: MIT
#pragma once

#include "app/commandline.h"

namespace palpate {

// OpenGL 3.3 core, no multisampling: set before any Q*Application exists.
void configureOpenGLFormat();
// Creates the QApplication and the main window on the command line's volume; returns the exit code.
int runGui(int &argc, char **argv, const CommandLine &cl);

} // namespace palpate
