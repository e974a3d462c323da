// SPDX-License-Identifier: MIT
// Compiled into every gl and gui test executable and the app of the sanitizer build (PALPATE_SANITIZE:
// tests/CMakeLists.txt, app/CMakeLists.txt). Nothing calls it; it installs itself as a Qt startup function.
//
// Why: at exit ~QApplication closes the X display, and Mesa's GLX then dlclose()s its DRI driver (swrast_dri.so,
// llvmpipe). The driver's globals were the only references to some of its own small allocations, so once it is
// unmapped LeakSanitizer, which reports after main() returns, sees those blocks as leaked (112 bytes, a stack of
// "<unknown module>" frames that no suppression can match). They are not leaks: with the driver still mapped its
// data segment is scanned and they are reachable. So just before the application object goes away every loaded
// module is marked RTLD_NODELETE: later dlclose() calls drop their references but nothing is unmapped, the
// sanitizer suite needs no Mesa suppression, and a real leak in our code (the executable) is still reported.
#include <QCoreApplication>

#include <dlfcn.h>
#include <link.h>

namespace {

void keepLoadedModulesMapped()
{
    dl_iterate_phdr(
        [](dl_phdr_info *info, std::size_t, void *) {
            // The executable (empty name) and the vDSO cannot be unloaded anyway.
            if (info->dlpi_name && info->dlpi_name[0] == '/') {
                if (void *h = dlopen(info->dlpi_name, RTLD_LAZY | RTLD_NOLOAD | RTLD_NODELETE))
                    dlclose(h); // drops the reference just taken; RTLD_NODELETE stays
            }
            return 0;
        },
        nullptr);
}

void installAtStartup()
{
    // Post routines run first thing in ~QGuiApplication, before the platform plugin closes the display.
    qAddPostRoutine(keepLoadedModulesMapped);
}

} // namespace

Q_COREAPP_STARTUP_FUNCTION(installAtStartup)
