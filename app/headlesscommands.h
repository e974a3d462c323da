// SPDX-License-Identifier: MIT
#pragma once

#include "app/commandline.h"

namespace palpate {

// The command-line modes that run without a window. Each returns the process exit code and prints errors
// (naming the file and the reason) to stderr.
int runInfoCommand(const CommandLine &cl);
int runConvertCommand(const CommandLine &cl);
int runRenderCommand(const CommandLine &cl);
int runPacsCommand(const CommandLine &cl); // --pacs-echo, --pacs-find, --pacs-get

// The volume the command line names: FILE, or the Shepp-Logan phantom when there is none.
QString inputSource(const CommandLine &cl);

} // namespace palpate
