// SPDX-License-Identifier: MIT
#include "benchregistry.h"

namespace palpate::bench {

std::map<QString, Command> &commands()
{
    static std::map<QString, Command> all;
    return all;
}

bool registerCommand(const QString &name, const QString &help, CommandFunction run)
{
    commands()[name] = Command { help, std::move(run) };
    return true;
}

} // namespace palpate::bench
