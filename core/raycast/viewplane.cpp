// SPDX-License-Identifier: MIT
#include "core/raycast/viewplane.h"

#include <algorithm>
#include <cmath>

namespace palpate {

std::optional<glm::dvec3> ViewPlane::intersect(const Ray &ray, const glm::dvec3 &point, const glm::dvec3 &normal)
{
    const double denom = glm::dot(ray.direction, normal);
    if (std::abs(denom) < 1e-12)
        return std::nullopt;
    const double t = glm::dot(point - ray.origin, normal) / denom;
    if (!(t > 0.0) || !std::isfinite(t))
        return std::nullopt;
    return ray.origin + t * ray.direction;
}

std::optional<QPointF> ViewPlane::project(const Camera &camera, const QSizeF &widget, const glm::dvec3 &lps)
{
    const double w = std::max(1.0, widget.width()), h = std::max(1.0, widget.height());
    const glm::dvec2 s = camera.imagePlaneScale(w / h);
    const glm::dvec3 v = lps - camera.position;
    const double depth = camera.orthographic ? 1.0 : glm::dot(v, camera.direction());
    if (!(depth > 1e-9))
        return std::nullopt;
    const double nx = glm::dot(v, camera.right()) / (depth * s.x);
    const double ny = glm::dot(v, camera.up()) / (depth * s.y);
    return QPointF((nx + 1.0) * 0.5 * w, (1.0 - ny) * 0.5 * h);
}

double ViewPlane::projectedRadius(const Camera &camera, const QSizeF &widget, const glm::dvec3 &lps, double radiusMm)
{
    const double h = std::max(1.0, widget.height());
    const glm::dvec2 s = camera.imagePlaneScale(std::max(1.0, widget.width()) / h);
    const double depth = camera.orthographic ? 1.0 : glm::dot(lps - camera.position, camera.direction());
    if (!(depth > 1e-9))
        return 0.0;
    return radiusMm / (depth * s.y) * 0.5 * h;
}

} // namespace palpate
