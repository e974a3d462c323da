// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/inversestart.h"
#include "core/volumegeometry.h"

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

namespace palpate {

// The forward displacement u of the deformation φ(X) = X + u(X), sampled on a regular node grid that spans
// the volume box (DESIGN.md, "Coordinates and the deformation model").
//
// Positions here are in *box millimetres*: along the volume's own axes, with 0 at the box corner (texture
// coordinate 0) and boxSizeMm at texture coordinate 1; box_mm = t * boxSizeMm. Node (a, b, c) sits at
// box_mm = (a, b, c) / (nodes - 1) * boxSizeMm. Displacements are in mm along the same axes. The GPU copy
// stores exactly these values; the shader and the CPU reference both sample them trilinearly, clamped.
class DisplacementField
{
public:
    DisplacementField() = default;
    DisplacementField(const glm::ivec3 &nodes, const glm::dvec3 &boxSizeMm); // zero field

    const glm::ivec3 &nodes() const { return m_nodes; }
    const glm::dvec3 &boxSizeMm() const { return m_box; }
    glm::dvec3 nodeSpacingMm() const;
    std::int64_t nodeCount() const { return std::int64_t(m_nodes.x) * m_nodes.y * m_nodes.z; }
    bool isEmpty() const { return nodeCount() == 0; }

    std::int64_t nodeIndex(int a, int b, int c) const
    {
        return a + std::int64_t(m_nodes.x) * (b + std::int64_t(m_nodes.y) * c);
    }
    glm::dvec3 nodeRestPosition(int a, int b, int c) const; // box mm
    const glm::vec3 &at(std::int64_t node) const { return m_u[std::size_t(node)]; }
    void set(std::int64_t node, const glm::vec3 &u);
    const std::vector<glm::vec3> &values() const { return m_u; } // x fastest, mm
    std::vector<glm::vec3> &mutableValues() { return m_u; } // caller must call touch() after writing

    // u at a rest position (box mm), trilinear between nodes, clamped to the border nodes.
    glm::dvec3 sample(const glm::dvec3 &boxMm) const { return sampleNodes(m_u, boxMm); }
    // Any per-node vector of this grid (u, the inverse start s), sampled like u.
    glm::dvec3 sampleNodes(const std::vector<glm::vec3> &values, const glm::dvec3 &boxMm) const;
    glm::dvec3 forward(const glm::dvec3 &restBoxMm) const { return restBoxMm + sample(restBoxMm); }

    // X = φ⁻¹(y), what the shader does (resources/shaders/raycast_sample.glsl): iteration 1 adds the inverse
    // offset s read at y (InverseStart), iterations 2..k are Newton steps with the exact Jacobian of the cell
    // (newtonStep); 0 gives y. Newton, not the fixed-point step X ← y − u(X): tissue limits of tenths let
    // |du/dX| pass 1 (void stretches freely), where the fixed point stalls or diverges (README, "Inverse").
    // lastArg, if given: where the last iteration read its field (y for iteration 1, else the previous
    // iterate), where the renderers take the gradient correction.
    glm::dvec3 inverse(const glm::dvec3 &deformedBoxMm, int iterations, glm::dvec3 *lastArg = nullptr) const;
    // One Newton step towards φ(X) = y from x: x − J(x)⁻¹ (φ(x) − y).
    glm::dvec3 newtonStep(const glm::dvec3 &y, const glm::dvec3 &x) const;
    // s at every node, solved on first use after a change (thread-safe; see InverseStart).
    const std::vector<glm::vec3> &inverseStart() const { return m_start.offsets(*this); }
    std::int64_t inverseStartLastSolvedNodes() const { return m_start.lastSolvedNodes(); }

    bool isZero() const;
    float maxMagnitude() const; // largest |u| in mm: the renderer grows its ray bounds by this

    // Resampled to another node count over the same box (trilinear).
    DisplacementField resampled(const glm::ivec3 &nodes) const;

    std::uint64_t revision() const { return m_revision; }
    void touch(); // bump the revision after writing values
    // The same when only the nodes in [lo, hi] changed: the inverse start is then solved again only near them.
    void touch(const glm::ivec3 &lo, const glm::ivec3 &hi);

    bool operator==(const DisplacementField &o) const
    {
        return m_nodes == o.m_nodes && m_box == o.m_box && m_u == o.m_u;
    }

private:
    glm::ivec3 m_nodes { 0 };
    glm::dvec3 m_box { 1.0 };
    std::vector<glm::vec3> m_u;
    std::uint64_t m_revision = 1;
    InverseStart m_start;
};

} // namespace palpate
