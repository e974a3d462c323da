// SPDX-License-Identifier: MIT
#include "render/gputimer.h"

namespace palpate {

void GpuTimer::begin(GlFunctions &gl)
{
    if (!m_queries[0])
        gl.glGenQueries(2, m_queries);
    const int other = 1 - m_current;
    if (m_pending[other]) {
        GLint available = 0;
        gl.glGetQueryObjectiv(m_queries[other], GL_QUERY_RESULT_AVAILABLE, &available);
        if (available) {
            GLuint64 ns = 0;
            gl.glGetQueryObjectui64v(m_queries[other], GL_QUERY_RESULT, &ns);
            m_lastMs = double(ns) * 1e-6;
            m_pending[other] = false;
        }
    }
    if (m_pending[m_current]) {
        // Still in flight two frames later: take it now rather than lose the query object.
        GLuint64 ns = 0;
        gl.glGetQueryObjectui64v(m_queries[m_current], GL_QUERY_RESULT, &ns);
        m_lastMs = double(ns) * 1e-6;
    }
    gl.glBeginQuery(GL_TIME_ELAPSED, m_queries[m_current]);
}

void GpuTimer::end(GlFunctions &gl)
{
    gl.glEndQuery(GL_TIME_ELAPSED);
    m_pending[m_current] = true;
    m_current = 1 - m_current;
}

void GpuTimer::release(GlFunctions &gl)
{
    if (m_queries[0])
        gl.glDeleteQueries(2, m_queries);
    m_queries[0] = m_queries[1] = 0;
    m_pending[0] = m_pending[1] = false;
}

} // namespace palpate
