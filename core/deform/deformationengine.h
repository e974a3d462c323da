// SPDX-License-Identifier: MIT
#pragma once

#include "core/deform/chainmail.h"
#include "core/deform/deformationstate.h"
#include "core/deform/deltarecorder.h"
#include "core/deform/nodedelta.h"
#include "core/deform/nodematerial.h"
#include "core/tf/transferfunction.h"
#include "core/volume.h"

#include <QString>

#include <functional>
#include <optional>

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

    // What each node is made of, from the volume's values through tf: its opacity (what it shows as empty is
    // void) and its stiffness curve (soft, stiff, bone), with CT air and lung void for a CT volume. The volume
    // is scanned once per grid (NodeMaterial::build); a TF change only reclassifies. A null volume means
    // uniform soft tissue and no contact test (a push then acts on every node it covers).
    void setMaterialSource(ConstVolumePtr volume, const TransferFunction &tf);
    TissueClass nodeClass(std::int64_t node) const { return m_mail.tissueClass(node); }
    const std::vector<TissueClass> &nodeClasses() const { return m_mail.classes(); }
    // Whether the material at a rest position (box mm) is tissue: what the push's contact test asks.
    bool isTissueAt(const glm::dvec3 &restBoxMm) const;
    // Extra pinned nodes (node order of the field; empty: none). ChainMailParams::pinBorder adds the faces.
    void setPinnedNodes(std::vector<std::uint8_t> pinned);
    bool isPinned(std::int64_t node) const { return m_mail.isPinned(node); }

    // The influence distance: beyond it (from the grabbed point, or from the push sphere's centre) nothing
    // moves. A stroke that names none (a negative value) uses influenceFactor times its radius; 0 turns
    // anchoring off. Three radii: a grab's own falloff ends at one radius, and soft tissue at its limits takes
    // the rest of a drag of up to about 0.6 radii over the next two (README, "Deformation model").
    static constexpr double influenceFactor = 3.0;
    static double defaultInfluenceMm(double radiusMm) { return influenceFactor * radiusMm; }

    // Grab: the tissue nodes (never void ones) within radiusMm (at least one node spacing) of the material
    // point move by w(d) * dragMm, w(d) = (1 - (d/r)^2)^2, then ChainMail spreads the move. When the anchored
    // surroundings (beyond influenceMm, and the box faces) would have to move, each node stops at the most its
    // links to them allow (ChainMail::solve): the tissue stretches to its limit and stays there.
    DeformationDelta grab(
        const glm::dvec3 &materialPointBoxMm, double radiusMm, const glm::dvec3 &dragMm, double influenceMm = -1.0);
    // Push: acts only on contact, when the sphere (deformed space) holds visible tissue (isTissueAt at the
    // rest position of sample points in it); a sphere in air moves nothing. In contact, the nodes inside the
    // sphere go to its surface: ahead along `direction` when given (the way the probe is driven: tissue in
    // its way is pressed in front of it, never squeezed out behind), else along the direction from the centre
    // to the tissue it holds (radially when the sphere is buried); then ChainMail, and nodes the wave pulls
    // back inside are pushed out again, up to three times. Anchored like grab, around `anchorBoxMm` when given
    // (a sweep passes where it began, so that however far the probe is driven, what lay beyond the influence
    // distance from its start stays), else around the centre.
    DeformationDelta push(const glm::dvec3 &centreBoxMm, double radiusMm, double influenceMm = -1.0,
        const glm::dvec3 &direction = glm::dvec3(0.0), const std::optional<glm::dvec3> &anchorBoxMm = std::nullopt);
    // After release: ChainMailParams::settleIterations sweeps of elastic relaxation over `nodes` (a stroke's
    // touched nodes), every node the stroke's operations held and the anchored nodes fixed. Logged as a Settle stroke,
    // which marks where a stroke ends.
    DeformationDelta settle(const std::vector<std::int64_t> &nodes);
    // Reset: every node back to zero.
    DeformationDelta reset();
    static double grabWeight(double distanceMm, double radiusMm);
    // Where the push's contact test found tissue in the sphere: whether it did, and the mean offset of the
    // tissue samples from the centre (deformed mm).
    struct Contact
    {
        bool touching = false;
        glm::dvec3 meanOffset { 0.0 };
    };
    Contact contact(const glm::dvec3 &centreBoxMm, double radiusMm) const;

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
    // Seeds the field (each seed stopping short where held nodes would move; the whole operation scaled down
    // only if that limit could not be found), propagates, then asks followUp
    // (when given) for seeds that still need moving, a few times, and relaxes.
    DeformationDelta runOperation(const SeedMaker &makeSeeds, const Stroke &stroke, const FollowUp &followUp = {});
    std::vector<ChainMail::Seed> pushSeeds(
        const glm::dvec3 &centre, double radiusMm, const glm::dvec3 &direction) const;
    void rebuildMail();
    void classifyNodes();
    void updatePins();
    void relaxTouched(int iterations, const std::vector<std::int64_t> &nodes);
    void anchorFor(const glm::dvec3 &point, double radiusMm, double influenceMm); // runOperation clears it

    VolumeGeometry m_volume;
    DisplacementField m_field;
    ChainMail m_mail;
    DeltaRecorder m_recorder;
    StrokeLog m_strokes;
    ConstVolumePtr m_materialVolume;
    TransferFunction m_materialTf;
    bool m_ctAir = false;
    NodeMaterial m_material; // built for m_materialVolume on the current grid
    std::vector<std::int64_t> m_lastSeeds; // the last operation's seed nodes: its relaxation keeps them
    std::vector<std::int64_t> m_strokeSeeds; // every seed since the last settle(), which keeps them all
    glm::dvec3 m_lastAnchor { 0.0 };
    double m_lastInfluence = 0.0;
    std::vector<std::uint8_t> m_userPins;
    std::vector<std::uint8_t> m_isSeed; // scratch, set and cleared for the seeds only
    float m_maxDisplacementBound = 0.0f; // an upper bound on |u|, for the push's candidate box
};

} // namespace palpate
