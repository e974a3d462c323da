// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/displacementfield.h"
#include "core/raycast/camera.h"
#include "core/raycast/deformedsampling.h"
#include "core/raycast/rayframe.h"
#include "core/raycast/rendersettings.h"
#include "core/raycast/rgbaimage.h"
#include "core/raycast/tftable.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <optional>

namespace palpate {

// The reference ray caster: the definition of what the GL renderer must draw. Same rays (RayFrame), same
// samples, the same baked TF table, shading, compositing and deformation inverse as the shaders in
// resources/shaders/, written plainly, single-threaded, without empty-space skipping (the GL renderer's skipping,
// for composite and the projections alike, only ever leaves out samples that cannot change the pixel, so this
// stays the definition of both). Tests compare the GPU
// image to this; the probe uses pickFirstVisible() to find what is under the cursor in the deformed volume.
class CpuRayCaster
{
public:
    static constexpr int defaultTableSize = 4096;

    // field may be null; a zero field is treated as none, exactly like the GL renderer does.
    CpuRayCaster(ConstVolumePtr volume, const TransferFunction &tf, const RenderSettings &settings,
        const DisplacementField *field = nullptr, int tableSize = defaultTableSize);

    RgbaImage render(const Camera &camera, int width, int height) const;
    // One pixel, premultiplied colour over the background, as floats in [0, 1].
    glm::vec3 castPixel(const RayFrame &frame, int x, int yFromTop, int width, int height) const;

    // The first point along the ray (LPS) where the accumulated composite opacity reaches `threshold`, in the
    // deformed volume and with the crop box and clip plane applied; nullopt when the ray never gets there.
    std::optional<glm::dvec3> pickFirstVisible(const Ray &rayLps, float threshold = 0.5f) const;

    // For a reference of a downsampled copy: take the TF range and the spacing that sample distances are
    // fractions of from the volume as loaded, as the GL renderer does.
    void matchSourceVolume(const Volume &source);

    const TfTable &table() const { return m_table; }
    double baseMinSpacing() const;

private:
    struct Sample
    {
        float value = 0.0f; // TF texture coordinate (u + 0.5) / size, as the shader computes it
        float inside = 1.0f; // 0 where the rest position falls outside the data
        glm::vec3 rest { 0.0f };
        glm::vec3 lastArg {
            0.0f
        }; // where the last inverse iteration sampled the field (the shading correction's point)
    };

    glm::vec3 restPosition(const glm::vec3 &y, glm::vec3 *lastArg = nullptr) const;
    float valueAt(const glm::vec3 &x) const;
    Sample sampleAt(const glm::vec3 &y) const;
    glm::vec3 gradientAt(const RayFrame &f, const glm::vec3 &x, const glm::vec3 &lastArg) const;
    glm::vec3 shade(const RayFrame &f, const glm::vec3 &rgb, const glm::vec3 &gradient) const;
    glm::vec4 lookup(float tc) const;
    RayFrame frameFor(const Camera &camera, double aspect) const; // ray bounds grown by rayGrowthMm()
    glm::vec3 castRay(const RayFrame &f, const TexRay &ray, float jitter) const;
    void bake();

    ConstVolumePtr m_volume;
    RenderSettings m_settings;
    const DisplacementField *m_field = nullptr;
    std::vector<glm::mat3> m_corrections; // core/raycast/deformedsampling.h
    const std::vector<glm::vec3> *m_start = nullptr; // the field's inverse start (DisplacementField::inverse)
    TfTable m_table;
    int m_tableSize = defaultTableSize;
    TransferFunction m_tf;
    glm::vec3 m_box { 1.0f };
    double m_lo = 0.0;
    double m_hi = 1.0;
    double m_baseMinSpacing = 0.0; // 0: the sampled volume's own
};

} // namespace palpate
