// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <mutex>
#include <vector>

namespace palpate {

class DisplacementField;

// The first iterate of the inverse map phi^-1 (DisplacementField::inverse): the inverse offset
// s(y_n) = phi^-1(y_n) - y_n solved to convergence at every node y_n of the deformation grid, read back trilinearly
// like u. One lookup of s puts the iteration within the interpolation error of s of the answer, where X = y starts
// it max |u| away; the fixed-point steps that follow shrink that by the field's Jacobian each. So three iterations
// meet a hundredth of a voxel even where a diagonal drag gives |du/dX| ~ 0.26 (ChainMail's default limits), which
// takes six from X = y (tests/unit/tst_chainmail.cpp, inverseAccuracy).
//
// s is a function of u alone: each node is solved from X = y_n to a fixed tolerance whatever came before, so a
// field reached by any history of strokes, undos and loads has the same s, bit for bit. After a stroke only the
// nodes whose inverse can have changed are solved again: those within the largest displacement (before or after)
// of the changed nodes' box.
//
// Owned by a DisplacementField, which invalidates it whenever u changes; offsets() brings it up to date on first
// use, under a lock, so renderers and resamplers on several threads may ask at once.
class InverseStart
{
public:
    InverseStart() = default;
    InverseStart(const InverseStart &other);
    InverseStart &operator=(const InverseStart &other);

    void invalidateAll();
    // The nodes in [lo, hi] changed.
    void invalidate(const glm::ivec3 &lo, const glm::ivec3 &hi);

    // s at every node (box mm, x fastest), current for `field`.
    const std::vector<glm::vec3> &offsets(const DisplacementField &field) const;
    // How many nodes the last update solved (for the benchmark and tests).
    std::int64_t lastSolvedNodes() const;

    // phi^-1(y) solved to |X + u(X) - y| < 1e-7 mm from X = y (Newton, with the fixed-point step as fallback).
    static glm::dvec3 solve(const DisplacementField &field, const glm::dvec3 &y);

private:
    void update(const DisplacementField &field) const;

    mutable std::mutex m_mutex;
    mutable std::vector<glm::vec3> m_s;
    mutable bool m_allStale = true;
    mutable glm::ivec3 m_lo { 0 }, m_hi { -1 }; // nodes changed since the last update
    mutable float m_maxOffsetMm = 0.0f; // max |s| after the last update
    mutable std::int64_t m_lastSolved = 0;
};

} // namespace palpate
