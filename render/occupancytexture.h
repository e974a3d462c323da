// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/brickranges.h"
#include "render/glfunctions.h"

#include <QString>

namespace palpate {

// TF-aware empty-space skipping: brick min/max ranges computed once per volume, classified against the baked
// TF table, turned into each brick's Chebyshev distance to the nearest visible brick and uploaded as an R8 3D
// texture (nearest filtering); re-classified when the table or the deformation's dilation changes.
class OccupancyTexture
{
public:
    void setVolume(const ConstVolumePtr &sampled);
    // field: null when undeformed; fieldVersion (DisplacementTexture::version) and the inverse iterations say
    // when to recompute. False when the texture could not be allocated (allocationError() says why): draw
    // without skipping then.
    bool update(GlFunctions &gl, const TfTable &table, std::uint64_t classificationKey, const DisplacementField *field,
        std::uint64_t fieldVersion, int iterations);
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
    std::uint64_t m_tableBake = 0;
    std::vector<std::uint8_t> m_rest; // classified in rest space
    std::vector<std::uint8_t> m_restDistance; // emptyDistance of m_rest
    std::vector<std::uint8_t> m_deformedDistance; // and of the last deformed classification, kept for toggling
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
