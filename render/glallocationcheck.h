// SPDX-License-Identifier: MIT
#pragma once

#include "render/glfunctions.h"

#include <QString>

namespace palpate {

// Drops any pending GL errors, so that the next textureAllocationError() sees only what follows.
void clearGlErrors(GlFunctions &gl);

// Whether the texture allocations since the last check took: empty when they did, else the failure in words
// ("out of GPU memory", or the GL error). Callers drain glGetError before allocating, release what they made on
// failure and carry on without it, so a GPU that runs out of memory costs a feature (with a message), never the app.
QString textureAllocationError(GlFunctions &gl);

// For tests: the next `count` checks report GL_OUT_OF_MEMORY, as a driver that ran out would (llvmpipe, in system
// memory, does not fail at any size a test can afford).
void simulateTextureAllocationFailures(int count);

} // namespace palpate
