// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/deformedsampling.h"
#include "render/glfunctions.h"

#include <QString>

namespace palpate {

// The displacement grid as three RGBA32F 3D textures holding exactly the field's values (mm) and the shading
// correction C = J^-T - I per node (core/raycast/deformedsampling.h), so the shader and the CPU reference
// interpolate the same numbers:
//   field  = (u.x, u.y, u.z, C[0][0])      corrB = (C[1][0], C[2][0], C[0][1], C[1][1])
//   corrC  = (C[2][1], C[0][2], C[1][2], C[2][2])        (glm's C[column][row])
// and which cells samples can move in at all (DeformedCells: the shader iterates only where a ray crosses them).
// A fourth, start = (s.x, s.y, s.z, 0), holds the inverse start s (core/deform/inversestart.h), the first
// iterate of phi^-1. Two more, R8 on the march grid (blocks of cells, nearest), hold each block's Chebyshev distance
// to the nearest block with a cell marked deformed (CellMarks::distance, with shading and without): the shader
// marches the one it needs to find where on a ray the iterations are.
// After an operation only the dirty node box goes up, with glTexSubImage3D, grown by one node because C takes
// central differences; the start's box grows by the largest displacement before or after (s moves with the
// tissue).
class DisplacementTexture
{
public:
    // Brings the texture up to date with `field`: a dirty box (inclusive node range) when one is pending and the
    // grid is unchanged, otherwise everything. Returns whether the field is active (present and non-zero).
    bool sync(GlFunctions &gl, const DisplacementField *field);
    void markDirty(const glm::ivec3 &nodeMin, const glm::ivec3 &nodeMax);
    void release(GlFunctions &gl);

    GLuint id() const { return m_id; }
    GLuint correctionB() const { return m_corrB; }
    GLuint correctionC() const { return m_corrC; }
    GLuint inverseStart() const { return m_start; }
    GLuint cellDistance(bool shading) const { return shading ? m_cellDistanceShaded : m_cellDistanceUnshaded; }
    const DeformedCells &cells() const { return m_cells; }
    bool active() const { return m_active; }
    float maxMagnitude() const { return m_maxMagnitude; }
    const glm::dvec3 &outwardLo() const { return m_outwardLo; } // outwardExtentMm() of the field
    const glm::dvec3 &outwardHi() const { return m_outwardHi; }
    std::int64_t uploadedNodes() const { return m_uploadedNodes; } // total nodes sent, for tests
    std::uint64_t version() const { return m_version; } // bumps on every upload: what depends on the values re-derives
    // Why the last sync could not allocate the textures (GPU memory), or empty; the field is then inactive.
    const QString &allocationError() const { return m_allocationError; }

private:
    void uploadBox(GlFunctions &gl, const DisplacementField &field, const glm::ivec3 &lo, const glm::ivec3 &hi);
    void uploadStartBox(GlFunctions &gl, const DisplacementField &field, const glm::ivec3 &lo, const glm::ivec3 &hi);
    void uploadCellDistance(GlFunctions &gl);

    GLuint m_id = 0;
    GLuint m_corrB = 0;
    GLuint m_corrC = 0;
    GLuint m_start = 0;
    GLuint m_cellDistanceShaded = 0;
    GLuint m_cellDistanceUnshaded = 0;
    DeformedCells m_cells;
    const DisplacementField *m_field = nullptr;
    glm::ivec3 m_nodes { 0 };
    std::uint64_t m_revision = 0;
    bool m_haveDirty = false;
    glm::ivec3 m_dirtyMin { 0 };
    glm::ivec3 m_dirtyMax { -1 };
    bool m_active = false;
    float m_maxMagnitude = 0.0f;
    glm::dvec3 m_outwardLo { 0.0 };
    glm::dvec3 m_outwardHi { 0.0 };
    std::int64_t m_uploadedNodes = 0;
    std::uint64_t m_version = 0;
    QString m_allocationError;
};

} // namespace palpate
