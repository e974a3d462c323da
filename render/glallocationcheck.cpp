// SPDX-License-Identifier: MIT
#include "render/glallocationcheck.h"

#include <atomic>

namespace palpate {

namespace {
std::atomic<int> simulatedFailures { 0 };
}

void clearGlErrors(GlFunctions &gl)
{
    while (gl.glGetError() != GL_NO_ERROR) { }
}

QString textureAllocationError(GlFunctions &gl)
{
    GLenum err = gl.glGetError();
    clearGlErrors(gl);
    int pending = simulatedFailures.load();
    while (pending > 0 && !simulatedFailures.compare_exchange_weak(pending, pending - 1)) { }
    if (pending > 0)
        err = GL_OUT_OF_MEMORY;
    if (err == GL_NO_ERROR)
        return {};
    return err == GL_OUT_OF_MEMORY ? QStringLiteral("out of GPU memory")
                                   : QStringLiteral("GL error 0x%1").arg(err, 0, 16);
}

void simulateTextureAllocationFailures(int count)
{
    simulatedFailures.store(count);
}

} // namespace palpate
