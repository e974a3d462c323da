// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/tftable.h"
#include "render/glfunctions.h"

namespace palpate {

// The transfer function as a 1D RGBA32F texture over the data range, opacity corrected for the step. Like
// VTK's vtkOpenGLVolumeRGBTable it re-bakes only when something it depends on changed: the TF's revision,
// the range, or the opacity exponent (the step changes with the sample distance and the level of detail).
class TfTexture
{
public:
    // Returns true when the table was re-baked (occupancy depends on it).
    bool update(GlFunctions &gl, const TransferFunction &tf, double lo, double hi, double opacityExponent, int size);
    void release(GlFunctions &gl);

    GLuint id() const { return m_id; }
    const TfTable &table() const { return m_table; }
    std::uint64_t bakeCount() const { return m_bakes; } // tests check re-uploads happen only on change
    // Changes only when which entries are transparent may have changed (TF, range, size), not with the
    // opacity exponent: a new sample distance (LOD) keeps the empty-space occupancy.
    std::uint64_t classificationKey() const { return m_classKey; }

private:
    GLuint m_id = 0;
    TfTable m_table;
    std::uint64_t m_tfRevision = 0;
    std::uint64_t m_bakes = 0;
    std::uint64_t m_classKey = 0;
};

} // namespace palpate
