// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/tissueclass.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <glm/glm.hpp>

#include <vector>

namespace palpate {

// What each deformation node is made of. The volume is scanned once per grid (the range of values in each
// node's cell, ±h/2 around it, and the value at the node); classifying against a transfer function is then
// cheap, so it runs again on every TF edit: air is whatever the TF shows as empty.
//
// A node is tissue when its own value is, and also when any voxel within one node spacing is (its trilinear
// support: so every cell that holds tissue has tissue corners, and a surface is never interpolated from void
// nodes that the probe does not hold); its class then comes from the stiffness curve at its own value. CT volumes
// (modality CT) also treat air and lung, below -400 HU, as void whatever the TF says.
class NodeMaterial
{
public:
    // Opacity (per mm, TF units) below which a value counts as empty.
    static constexpr double visibleOpacity = 0.002;
    static constexpr double ctAirHu = -400.0;

    void build(const Volume &volume, const glm::ivec3 &nodes);
    bool isEmpty() const { return m_centre.empty(); }
    const glm::ivec3 &nodes() const { return m_nodes; }

    // Per node, field order. ctAir: apply the CT air rule.
    std::vector<TissueClass> classify(const TransferFunction &tf, bool ctAir) const;
    // Per node: whether its own value is tissue (not only a voxel near it): what a box face holds fixed.
    std::vector<std::uint8_t> solid(const TransferFunction &tf, bool ctAir) const;

    static bool isTissueValue(double value, const TransferFunction &tf, bool ctAir);
    static TissueClass classOfTissue(double stiffness);
    // The largest TF opacity over [lo, hi] (the TF is piecewise linear: ends and the points between).
    static double maxOpacity(const TransferFunction &tf, double lo, double hi);
    static bool isCt(const Volume &volume);

private:
    glm::ivec3 m_nodes { 0 };
    std::vector<float> m_centre, m_min, m_max;
};

} // namespace palpate
