// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/camera.h"

#include <QPointF>
#include <QSizeF>

#include <glm/glm.hpp>

#include <optional>

namespace palpate {

// The geometry between the screen and LPS space that the probes need: where a pixel's ray meets the plane
// parallel to the screen through a point (perspective-correct unprojection: the ray is the camera's own),
// and where a point and a sphere radius land on the screen (for drawing the probe).
class ViewPlane
{
public:
    // The point where `ray` meets the plane through `point` with normal `normal`; nullopt when parallel or behind.
    static std::optional<glm::dvec3> intersect(const Ray &ray, const glm::dvec3 &point, const glm::dvec3 &normal);
    // Widget pixel of an LPS point (y down), as VolumeView::pixelRay inverts; nullopt behind the eye.
    static std::optional<QPointF> project(const Camera &camera, const QSizeF &widget, const glm::dvec3 &lps);
    // Screen radius in pixels of a sphere of radiusMm at lps (its silhouette, to first order).
    static double projectedRadius(const Camera &camera, const QSizeF &widget, const glm::dvec3 &lps, double radiusMm);
};

} // namespace palpate
