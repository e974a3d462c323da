// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/camera.h"
#include "core/raycast/rendersettings.h"
#include "core/volumegeometry.h"

#include <glm/glm.hpp>

#include <optional>

namespace palpate {

// A ray in volume texture coordinates; the parameter t along it is in world (LPS) millimetres.
struct TexRay
{
    glm::vec3 origin { 0.0f };
    glm::vec3 dir { 0.0f };
};

// Everything a frame's rays need, in the volume's texture space ([0,1]^3 spans the box). The GL renderer
// uploads these as uniforms; the CPU reference uses them directly, in the same single-precision arithmetic,
// so the two cast the same rays and take the same samples.
struct RayFrame
{
    glm::vec3 eye { 0.0f }; // texture coordinates
    glm::vec3 forward { 0.0f }; // unit world direction, mapped to texture space
    glm::vec3 right { 0.0f }; // image-plane offset per ndc unit (perspective: at unit distance)
    glm::vec3 up { 0.0f };
    float rightLen2 = 0.0f; // world squared length of right / up, to normalise perspective rays
    float upLen2 = 0.0f;
    bool orthographic = false;

    glm::vec3 boundsMin { 0.0f }; // ray bounds: the box (grown by the largest displacement) within the crop box
    glm::vec3 boundsMax { 1.0f };
    bool clipEnabled = false;
    glm::vec4 clipPlane { 0.0f }; // dot(p, xyz) + w >= 0 keeps p (texture coordinates)

    float step = 1.0f; // world mm between samples
    float opacityExponent = 1.0f; // step / opacity unit distance
    glm::vec3 gradDelta { 0.0f }; // one texel along each axis, texture units
    glm::vec3 gradScale { 0.0f }; // 1 / (2 texel mm): central differences per mm
    glm::vec3 lightDir { 0.0f }; // headlight toward the eye, unit, in box axes

    TexRay ray(const glm::vec2 &ndc) const;
    // The part of the ray inside the bounds and on the kept side of the clip plane; false when empty.
    bool span(const TexRay &r, float &tNear, float &tFar) const;
};

// geometry: the grid the renderer samples (possibly downsampled); baseMinSpacing: the smallest spacing of the
// volume as loaded, which sample and opacity unit distances are fractions of.
RayFrame makeRayFrame(const VolumeGeometry &geometry, double baseMinSpacing, const Camera &camera, double aspect,
    const RenderSettings &settings, double maxDisplacementMm);
// The ray bounds grown per face (mm along the box axes, low and high side): see rayGrowthMm() in
// core/raycast/deformedsampling.h, which grows only where the deformation can carry tissue out of the box.
RayFrame makeRayFrame(const VolumeGeometry &geometry, double baseMinSpacing, const Camera &camera, double aspect,
    const RenderSettings &settings, const glm::dvec3 &growLoMm, const glm::dvec3 &growHiMm);

// Where a ray (LPS) enters the volume box grown by growMm on every side (t >= 0 only): the tools' first
// guess before the TF-aware pick. nullopt when it misses.
std::optional<glm::dvec3> rayEntryPoint(const VolumeGeometry &geometry, const Ray &rayLps, double growMm = 0.0);

// Pixel centre (x right, y down from the top row) to normalised device coordinates (y up).
glm::vec2 pixelToNdc(int x, int yFromTop, int width, int height);

// Ray-start jitter in [0, 1) for a pixel, a fixed hash so a still image does not shimmer.
float jitterHash(int x, int yFromBottom);

} // namespace palpate
