// SPDX-License-Identifier: MIT
#pragma once

#include "render/glfunctions.h"

namespace palpate {

// Frame GPU time with GL_TIME_ELAPSED queries, never blocking: two queries alternate, and each frame reads the
// previous frame's result only if it is already available.
class GpuTimer
{
public:
    void begin(GlFunctions &gl);
    void end(GlFunctions &gl);
    void release(GlFunctions &gl);
    double lastMs() const { return m_lastMs; } // -1 until a result has arrived

private:
    GLuint m_queries[2] = { 0, 0 };
    bool m_pending[2] = { false, false };
    int m_current = 0;
    double m_lastMs = -1.0;
};

} // namespace palpate
