// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

namespace palpate {

// The six standard views in LPS patient space (L = +X, P = +Y, S = +Z). "Anterior" looks at the patient's
// front: the eye is on the anterior side (-Y) looking toward +Y, superior up.
enum class StandardView { Anterior, Posterior, Left, Right, Superior, Inferior };

struct Ray
{
    glm::dvec3 origin { 0.0 };
    glm::dvec3 direction { 0.0, 0.0, 1.0 }; // unit length
};

// An orbit camera in LPS millimetres with VTK's semantics (azimuth about the view-up through the focal point,
// elevation about the right axis), so the render benchmark's camera path means the same thing as VTK's.
class Camera
{
public:
    // A default camera is the anterior view (StandardView::Anterior), superior up, as a view opens.
    glm::dvec3 position { 0.0, -1.0, 0.0 };
    glm::dvec3 focalPoint { 0.0 };
    glm::dvec3 viewUp { 0.0, 0.0, 1.0 };
    double viewAngleDeg = 30.0; // vertical, perspective
    bool orthographic = false;
    double parallelScale = 1.0; // half the view height in mm, orthographic

    glm::dvec3 direction() const; // unit, eye toward focal point
    glm::dvec3 right() const; // unit
    glm::dvec3 up() const; // unit, orthogonal to direction
    double distance() const;

    // Frames a sphere (centre, radius) keeping the current view direction: distance = radius / sin(angle/2).
    void reset(const glm::dvec3 &centre, double radius);
    void setStandardView(StandardView view, const glm::dvec3 &centre, double radius);

    void azimuth(double degrees);
    void elevation(double degrees);
    void orbit(double azimuthDeg, double elevationDeg)
    {
        azimuth(azimuthDeg);
        elevation(elevationDeg);
    }
    void orthogonalizeViewUp();
    // Moves eye and focal point in the view plane by a fraction of the view height (ndc units / 2).
    void pan(const glm::dvec2 &ndcDelta, double aspect);
    void zoom(double factor); // > 1 moves closer (perspective) or magnifies (orthographic)

    // The ray through a point of the image plane in normalised device coordinates [-1, 1]^2 (y up).
    Ray rayThrough(const glm::dvec2 &ndc, double aspect) const;
    // Scales that map ndc to the image plane at unit distance (perspective) or to mm (orthographic).
    glm::dvec2 imagePlaneScale(double aspect) const;

    glm::dmat4 viewMatrix() const;
    glm::dmat4 projectionMatrix(double aspect, double nearMm, double farMm) const;

    bool operator==(const Camera &) const = default;
};

} // namespace palpate
