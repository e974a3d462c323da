// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/deformedresample.h"
#include "core/volume.h"
#include "render/glfunctions.h"

#include <QString>

namespace palpate {

// The GPU copy of a volume: 8/16-bit integers as normalised R8/R16 textures (signed types shifted by 2^(b-1)
// so the mapping stays exact and linear), 32-bit integers and floats as R32F. texel * valueScale + valueOffset
// gives data units back, so transfer functions stay in data units.
class VolumeTexture
{
public:
    // Uploads `volume` (downsampled first when it exceeds maxDim or budgetBytes; then notice() says so).
    bool upload(GlFunctions &gl, const ConstVolumePtr &volume, std::int64_t budgetBytes, QString *error);
    void release(GlFunctions &gl);
    // Writes the voxels `box` of `values` (of the sampled volume's type) at voxel `at` of the texture: a resampled
    // deformation (DeformedResample), or the sampled volume's own voxels to restore them.
    void uploadRegion(GlFunctions &gl, const Volume &values, const VoxelBox &box, const glm::ivec3 &at);

    GLuint id() const { return m_id; }
    const ConstVolumePtr &source() const { return m_source; } // what the user loaded
    const ConstVolumePtr &sampled() const { return m_sampled; } // what the texture holds (maybe downsampled)
    std::uint64_t sourceRevision() const { return m_revision; }
    float valueScale() const { return m_scale; }
    float valueOffset() const { return m_offset; }
    const QString &notice() const { return m_notice; }

private:
    GLuint m_id = 0;
    ConstVolumePtr m_source;
    ConstVolumePtr m_sampled;
    std::uint64_t m_revision = 0;
    float m_scale = 1.0f;
    float m_offset = 0.0f;
    QString m_notice;
};

} // namespace palpate
