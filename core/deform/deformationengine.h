// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmail.h"
#include "core/deform/deformationstate.h"
#include "core/deform/deltarecorder.h"
#include "core/deform/nodedelta.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <QString>

#include <functional>

namespace palpate {

// The deformation of one volume: a DisplacementField over the volume box, driven by ChainMail.
// All points and vectors are in box mm (DeformationGrid converts from LPS or texture coordinates).
// Each operation returns the sparse delta it made; apply()/revert() replay it bit-exactly (undo/redo).
class DeformationEngine
{
public:
    DeformationEngine();
    explicit DeformationEngine(const VolumeGeometry &volume, int targetNodes = 32, const ChainMailParams &params = {});

    // A new volume: zero field on `nodes` (clamped to 4..128 per axis), empty stroke log, uniform stiffness.
    void setVolume(const VolumeGeometry &volume, const glm::ivec3 &nodes);
    const VolumeGeometry &volumeGeometry() const { return m_volume; }
    const DisplacementField &field() const { return m_field; }
    const glm::ivec3 &nodes() const { return m_field.nodes(); }

    // Resamples the current field onto another node grid (trilinear) and re-samples the stiffness.
    void setResolution(const glm::ivec3 &nodes);

    const ChainMailParams &params() const { return m_mail.params(); }
    bool setParams(const ChainMailParams &params); // false (unchanged) when !params.isValid()

    // Per-node stiffness from the volume's values through tf's stiffness curve, sampled once here and again on
    // setResolution, never per operation. A null volume or an empty curve means uniform soft tissue.
    void setStiffnessSource(ConstVolumePtr volume, const TransferFunction &tf);
    float nodeStiffness(std::int64_t node) const { return m_mail.stiffness(node); }
    // Extra pinned nodes (node order of the field; empty: none). ChainMailParams::pinBorder adds the faces.
    void setPinnedNodes(std::vector<std::uint8_t> pinned);
    bool isPinned(std::int64_t node) const { return m_mail.isPinned(node); }

    // Grab: nodes within radiusMm (at least one node spacing) of the material point move by w(d) * dragMm,
    // w(d) = (1 - (d/r)^2)^2, then ChainMail spreads the move.
    DeformationDelta grab(const glm::dvec3 &materialPointBoxMm, double radiusMm, const glm::dvec3 &dragMm);
    // Push: nodes whose deformed position lies inside the sphere go to its surface, then ChainMail. They leave
    // along the sphere's mean outward direction over the covered nodes (radially when the sphere is buried
    // and that mean is short), so that neighbours do not tear apart; nodes the wave pulls back inside are
    // pushed out again, up to three times.
    DeformationDelta push(const glm::dvec3 &centreBoxMm, double radiusMm);
    // Reset: every node back to zero.
    DeformationDelta reset();
    static double grabWeight(double distanceMm, double radiusMm);

    // Undo/redo: set each node of the delta to its after (apply) or before (revert) value, and log or drop
    // its stroke.
    void apply(const DeformationDelta &delta);
    void revert(const DeformationDelta &delta);

    const StrokeLog &strokes() const { return m_strokes; }
    double maxConstraintViolationMm() const { return m_mail.maxViolationMm(m_field); }

    // The whole state, and replacing it (refused, with the reason in *error, when made for another volume grid
    // or when inconsistent; the current deformation is then kept).
    DeformationState state() const;
    bool setState(DeformationState state, QString *error);

private:
    using SeedMaker = std::function<std::vector<ChainMail::Seed>(double scale)>;
    using FollowUp = std::function<std::vector<ChainMail::Seed>()>;
    void touchNodesOf(const DeformationDelta &delta);
    // Seeds the field (scaled down when pinned nodes stop the full operation), propagates, then asks followUp
    // (when given) for seeds that still need moving, a few times, and relaxes.
    DeformationDelta runOperation(const SeedMaker &makeSeeds, const Stroke &stroke, const FollowUp &followUp = {});
    std::vector<ChainMail::Seed> pushSeeds(const glm::dvec3 &centre, double radiusMm, double scale) const;
    void rebuildMail();
    void sampleStiffness();
    void updatePins();

    VolumeGeometry m_volume;
    DisplacementField m_field;
    ChainMail m_mail;
    DeltaRecorder m_recorder;
    StrokeLog m_strokes;
    ConstVolumePtr m_stiffnessVolume;
    TransferFunction m_stiffnessTf;
    std::vector<std::uint8_t> m_userPins;
    std::vector<std::uint8_t> m_isSeed; // scratch, set and cleared for the seeds only
    float m_maxDisplacementBound = 0.0f; // an upper bound on |u|, for the push's candidate box
};

} // namespace palpate
