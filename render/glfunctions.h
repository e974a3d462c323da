// SPDX-License-Identifier: MIT
#pragma once

#include <QOpenGLFunctions_3_3_Core>

namespace palpate {

// The renderer targets OpenGL 3.3 core (what llvmpipe and every desktop GPU since 2010 give us).
using GlFunctions = QOpenGLFunctions_3_3_Core;

} // namespace palpate
