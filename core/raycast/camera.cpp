// SPDX-License-Identifier: MIT
#include "core/raycast/camera.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>

namespace palpate {

namespace {

glm::dvec3 rotate(const glm::dvec3 &v, const glm::dvec3 &axis, double degrees)
{
    const glm::dvec3 k = glm::normalize(axis);
    const double a = glm::radians(degrees);
    const double c = std::cos(a);
    const double s = std::sin(a);
    return v * c + glm::cross(k, v) * s + k * glm::dot(k, v) * (1.0 - c); // Rodrigues
}

} // namespace

glm::dvec3 Camera::direction() const
{
    const glm::dvec3 d = focalPoint - position;
    const double len = glm::length(d);
    return len > 0.0 ? d / len : glm::dvec3(0.0, 0.0, -1.0);
}

glm::dvec3 Camera::right() const
{
    glm::dvec3 r = glm::cross(direction(), viewUp);
    const double len = glm::length(r);
    if (len < 1e-12) { // view-up parallel to the view direction: pick any perpendicular
        const glm::dvec3 d = direction();
        r = glm::cross(d, std::abs(d.x) < 0.9 ? glm::dvec3(1, 0, 0) : glm::dvec3(0, 1, 0));
        return glm::normalize(r);
    }
    return r / len;
}

glm::dvec3 Camera::up() const
{
    return glm::cross(right(), direction());
}

double Camera::distance() const
{
    return glm::length(focalPoint - position);
}

void Camera::reset(const glm::dvec3 &centre, double radius)
{
    const glm::dvec3 d = direction();
    const double r = radius > 0.0 ? radius : 1.0;
    const double dist = r / std::sin(glm::radians(std::clamp(viewAngleDeg, 1.0, 170.0)) * 0.5);
    focalPoint = centre;
    position = centre - d * dist;
    parallelScale = r;
    orthogonalizeViewUp();
}

void Camera::setStandardView(StandardView view, const glm::dvec3 &centre, double radius)
{
    // Eye offset direction (from the centre toward the eye) and the up vector, in LPS.
    glm::dvec3 eye(0.0, -1.0, 0.0);
    glm::dvec3 upVec(0.0, 0.0, 1.0);
    switch (view) {
    case StandardView::Anterior:
        eye = { 0, -1, 0 };
        upVec = { 0, 0, 1 };
        break;
    case StandardView::Posterior:
        eye = { 0, 1, 0 };
        upVec = { 0, 0, 1 };
        break;
    case StandardView::Left:
        eye = { 1, 0, 0 };
        upVec = { 0, 0, 1 };
        break; // patient's left is +X
    case StandardView::Right:
        eye = { -1, 0, 0 };
        upVec = { 0, 0, 1 };
        break;
    case StandardView::Superior:
        eye = { 0, 0, 1 };
        upVec = { 0, -1, 0 };
        break; // anterior at the top
    case StandardView::Inferior:
        eye = { 0, 0, -1 };
        upVec = { 0, -1, 0 };
        break;
    }
    focalPoint = centre;
    position = centre + eye;
    viewUp = upVec;
    reset(centre, radius);
}

void Camera::azimuth(double degrees)
{
    position = focalPoint + rotate(position - focalPoint, viewUp, degrees);
}

void Camera::elevation(double degrees)
{
    // VTK rotates about minus the first row of the view transform, i.e. -right.
    position = focalPoint + rotate(position - focalPoint, -right(), degrees);
    orthogonalizeViewUp();
}

void Camera::orthogonalizeViewUp()
{
    viewUp = up();
}

void Camera::pan(const glm::dvec2 &ndcDelta, double aspect)
{
    const glm::dvec2 s = imagePlaneScale(aspect);
    const double depth = orthographic ? 1.0 : distance();
    const glm::dvec3 shift = right() * (ndcDelta.x * s.x * depth) + up() * (ndcDelta.y * s.y * depth);
    position -= shift;
    focalPoint -= shift;
}

void Camera::zoom(double factor)
{
    if (!(factor > 0.0))
        return;
    if (orthographic) {
        parallelScale /= factor;
        return;
    }
    const glm::dvec3 d = direction();
    position = focalPoint - d * (distance() / factor);
}

glm::dvec2 Camera::imagePlaneScale(double aspect) const
{
    const double h = orthographic ? parallelScale : std::tan(glm::radians(viewAngleDeg) * 0.5);
    return { h * aspect, h };
}

Ray Camera::rayThrough(const glm::dvec2 &ndc, double aspect) const
{
    const glm::dvec2 s = imagePlaneScale(aspect);
    const glm::dvec3 offset = right() * (ndc.x * s.x) + up() * (ndc.y * s.y);
    Ray ray;
    if (orthographic) {
        ray.origin = position + offset;
        ray.direction = direction();
    } else {
        ray.origin = position;
        ray.direction = glm::normalize(direction() + offset);
    }
    return ray;
}

glm::dmat4 Camera::viewMatrix() const
{
    return glm::lookAt(position, focalPoint, up());
}

glm::dmat4 Camera::projectionMatrix(double aspect, double nearMm, double farMm) const
{
    if (orthographic)
        return glm::ortho(
            -parallelScale * aspect, parallelScale * aspect, -parallelScale, parallelScale, nearMm, farMm);
    return glm::perspective(glm::radians(viewAngleDeg), aspect, nearMm, farMm);
}

} // namespace palpate
