// SPDX-License-Identifier: MIT
#pragma once

#include <QStringList>

#include <functional>
#include <map>

namespace palpate::bench {

// palpate-bench subcommands register themselves from their own file:
//   static const bool registered = registerCommand("render", "GPU ray caster under PROTOCOL.md", runRender);
// and main() dispatches `palpate-bench NAME args...` to the one named. args excludes the program and NAME.
using CommandFunction = std::function<int(const QStringList &args)>;

struct Command
{
    QString help;
    CommandFunction run;
};

std::map<QString, Command> &commands();
bool registerCommand(const QString &name, const QString &help, CommandFunction run);

} // namespace palpate::bench
