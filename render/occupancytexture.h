// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/brickranges.h"
#include "core/raycast/deformedresample.h"
#include "render/glfunctions.h"

#include <QString>

namespace palpate {

// TF-aware empty-space skipping: brick min/max ranges computed once per volume, classified against the baked
// TF table for the blend mode (classifyRanges), turned into each brick's Chebyshev distance to the nearest brick
// that may show something and uploaded as a 3D texture (nearest filtering); re-classified when the table, the
// mode or the deformation's dilation changes.
// - Composite: R8, the distance.
// - MIP / MinIP: RG32F, the distance / 255 and a bound on the brick's sample values, in TF texture coordinates:
//   above the largest (MIP) or below the smallest (MinIP) value a sample of the brick can take, by `boundMargin`,
//   which covers the GPU's single-precision rounding of the samples. Deformed, both come from the ranges each
//   deformed brick can read (gatherRanges), as composite's occupancy does.
// - Isosurface: R8, the distance to the nearest brick whose largest sample (raised by `boundMargin`, in TF texture
//   coordinates) reaches the threshold; undeformed (and resampled) only, as the renderer asks.
// - Average: RG32F, 1 / 255 (one brick) where a brick holds one value only, else 0, and that value as the shader
//   sums it, round(v * 2^16) (bricks whose value lies within the margin of a rounding tie are left out); undeformed
//   only.
class OccupancyTexture
{
public:
    void setVolume(const ConstVolumePtr &sampled);
    // While the renderer draws a resampled deformation (DeformedResample) as an undeformed volume: the bricks whose
    // bordered window lies within `box` take their ranges from `values` (voxel 0 at box.lo), the others keep
    // theirs, and the undeformed classification uses these. Null goes back to the volume's own ranges.
    void setResampled(const Volume *values, const VoxelBox &box);
    // field: null when undeformed; fieldVersion (DisplacementTexture::version) and the inverse iterations say
    // when to recompute. False when the texture could not be allocated (allocationError() says why): draw
    // without skipping then.
    // isoValue: the isosurface's threshold in data units (BlendMode::Isosurface only).
    bool update(GlFunctions &gl, const TfTable &table, std::uint64_t classificationKey, BlendMode mode,
        double boundMargin, const DisplacementField *field, std::uint64_t fieldVersion, int iterations,
        double isoValue = 0.0);
    // A voxel of the sampled volume that holds its largest (maximum) or smallest value.
    glm::ivec3 extremeVoxel(bool maximum) const { return maximum ? m_maxVoxel : m_minVoxel; }
    void release(GlFunctions &gl);

    GLuint id() const { return m_id; }
    const BrickRanges &ranges() const { return m_ranges; }
    glm::vec3 brickScale() const; // texture -> brick coordinates
    glm::vec3 occScale() const; // brick coordinates -> occupancy texture coordinates
    glm::dvec3 brickSizeMm() const;
    double emptyFraction() const { return m_emptyFraction; }
    const QString &allocationError() const { return m_allocationError; }

private:
    GLuint m_id = 0;
    ConstVolumePtr m_volume;
    BrickRanges m_ranges;
    BrickRanges m_resampledRanges; // m_ranges with the resampled box's bricks replaced
    bool m_useResampled = false;
    std::uint64_t m_tableBake = 0;
    BlendMode m_mode = BlendMode::Composite;
    double m_boundMargin = 0.0;
    double m_isoValue = 0.0;
    glm::ivec3 m_maxVoxel { 0 };
    glm::ivec3 m_minVoxel { 0 };
    std::vector<std::uint8_t> m_rest; // classified in rest space
    std::vector<float> m_restBound; // MIP / MinIP
    std::vector<std::uint8_t> m_restDistance; // emptyDistance of m_rest
    std::vector<std::uint8_t> m_deformedDistance; // and of the last deformed classification, kept for toggling
    std::vector<float> m_deformedBound;
    const DisplacementField *m_deformedField = nullptr;
    std::uint64_t m_deformedRevision = 0;
    double m_deformedEmpty = 0.0;
    const DisplacementField *m_field = nullptr;
    std::uint64_t m_fieldRevision = 0;
    bool m_dirty = true;
    double m_emptyFraction = 0.0;
    QString m_allocationError;
};

} // namespace palpate
