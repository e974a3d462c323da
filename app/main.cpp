// SPDX-License-Identifier: MIT
#include <QCoreApplication>
#include <cstdio>

int main(int argc, char **argv)
{
    QCoreApplication app(argc, argv);
    std::printf("palpate %s\n", PALPATE_VERSION);
    return 0;
}
