// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

namespace palpate {

enum class BlendMode { Composite, Maximum, Minimum, Average, Isosurface };

// Phong-style material of the gradient shading (VTK's defaults of the render protocol).
struct ShadingMaterial
{
    float ambient = 0.2f;
    float diffuse = 0.7f;
    float specular = 0.3f;
    float specularPower = 20.0f;

    bool operator==(const ShadingMaterial &) const = default;
};

// Keeps the part of the volume inside [min, max], given as fractions of the volume box (texture coordinates),
// so a crop survives a change of spacing. Applies in deformed space: what is cropped is what the user sees.
struct CropBox
{
    bool enabled = false;
    glm::dvec3 min { 0.0 };
    glm::dvec3 max { 1.0 };

    bool operator==(const CropBox &) const = default;
};

// Keeps the half space dot(p - point, normal) >= 0, in LPS millimetres.
struct ClipPlane
{
    bool enabled = false;
    glm::dvec3 point { 0.0 };
    glm::dvec3 normal { 0.0, 0.0, 1.0 };

    bool operator==(const ClipPlane &) const = default;
};

// Everything about how a frame is ray cast, shared by the GL renderer and the CPU reference so that both
// compute the same function.
struct RenderSettings
{
    BlendMode blendMode = BlendMode::Composite;
    double isoValue = 0.0; // data units, for BlendMode::Isosurface

    bool shading = false;
    ShadingMaterial material;

    bool jitter = false; // ray-start jitter against wood-grain artefacts
    bool emptySpaceSkipping = true; // composite, MIP, MinIP, average (blend_*.glsl); never changes the image (tested)

    double sampleDistance = 0.5; // fraction of the smallest voxel spacing
    double opacityUnitDistance = 1.0; // fraction of the smallest voxel spacing; TF opacity is per this length

    CropBox crop;
    ClipPlane clip;

    // Interactive level of detail, set by the view's LodController while the user interacts:
    // the sample distance is multiplied by lodSampleScale (>= 1), the image resolution by lodResolutionScale (<= 1).
    double lodSampleScale = 1.0;
    double lodResolutionScale = 1.0;
    double targetFrameMs = 50.0;

    // Iterations of phi^-1 per sample in a refined frame: the inverse start s, then Newton steps
    // (DisplacementField::inverse). 6 meets a fiftieth of a voxel at the tissue limits with margin (README,
    // "Inverse"); interactiveInverseIterations while the tissue is being dragged (a tenth of a voxel).
    int inverseIterations = 6;
    int interactiveInverseIterations = 5;

    // A deformation that holds still may be drawn from a resampling of its region (render/resampleddeformation.h):
    // frames then cost what undeformed ones do, and interpolate V' between voxel centres where the inverse would
    // be taken at each sample. The view asks for it whenever the tissue is not being dragged; composite,
    // isosurface and average (MIP and MinIP always take the inverse). Off: every sample takes the inverse, as the
    // CPU reference does (what the GL = CPU tests compare).
    bool resampleSettledDeformation = false;

    glm::vec3 background { 0.0f };

    bool operator==(const RenderSettings &) const = default;
};

} // namespace palpate
