// SPDX-License-Identifier: MIT
#pragma once

#include "render/glfunctions.h"

namespace palpate {

// A new 3D texture, bound to GL_TEXTURE_3D: one mip level, clamped to its edge texels on every axis (the ray caster
// and the CPU reference both clamp), with `filter` (GL_LINEAR for values, GL_NEAREST for the occupancy) for
// minification and magnification. Every 3D texture the renderer owns starts here.
GLuint createTexture3D(GlFunctions &gl, GLint filter);

} // namespace palpate
