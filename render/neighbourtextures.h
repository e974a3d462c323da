// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/deformedresample.h"
#include "core/volume.h"
#include "render/glfunctions.h"

namespace palpate {

// Shading's central differences in two fetches instead of seven. Linear filtering commutes with shifting
// by whole texels, so a texture whose channels hold the voxel and its neighbours returns, at any position p,
// exactly V(p) and V(p +- one texel) — the same numbers the seven fetches of VTK-style on-the-fly central
// differences would give (borders included: clamping shifts with them). These are raw voxel values, not
// precomputed gradients: nothing is quantised beyond the volume's own type.
//   plus(i)  = (V(i), V(i+x), V(i+y), V(i+z))
//   minus(i) = (V(i-x), V(i-y), V(i-z), 0)
// Made only when shading is on and they fit the budget (8 texels per voxel of the volume's width).
class NeighbourTextures
{
public:
    bool upload(GlFunctions &gl, const Volume &sampled, std::int64_t budgetBytes);
    // Rewrites the texels of `region` from `values`, a volume whose voxel 0 sits at voxel valuesAt of the uploaded
    // one and that holds the region grown by one (clamped to the volume): a resampled deformation, or the
    // uploaded volume itself to restore it.
    void uploadRegion(GlFunctions &gl, const Volume &values, const glm::ivec3 &valuesAt, const VoxelBox &region);
    void release(GlFunctions &gl);

    bool valid() const { return m_plus != 0; }
    GLuint plus() const { return m_plus; }
    GLuint minus() const { return m_minus; }
    const Volume *source() const { return m_source; }
    std::uint64_t revision() const { return m_revision; }
    static std::int64_t bytesNeeded(const Volume &v);

private:
    void writeRegion(GlFunctions &gl, const Volume &values, const glm::ivec3 &valuesAt, const VoxelBox &region);

    GLuint m_plus = 0;
    GLuint m_minus = 0;
    const Volume *m_source = nullptr;
    glm::ivec3 m_dims { 0 };
    std::uint64_t m_revision = 0;
};

} // namespace palpate
