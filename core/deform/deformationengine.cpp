// SPDX-License-Identifier: MIT
#include "core/deform/deformationengine.h"

#include "core/deform/deformationgrid.h"

#include <QLoggingCategory>

#include <algorithm>
#include <cmath>

Q_LOGGING_CATEGORY(lcDeform, "palpate.deform")

namespace palpate {

namespace {
// How many halvings of an operation to try when ChainMail could not limit its seeds (a fallback; each try is a
// whole solve). Six: the drag that saturates is found to 1/64 of itself.
constexpr int pinBisectionSteps = 6;
} // namespace

DeformationEngine::DeformationEngine() = default;

DeformationEngine::DeformationEngine(const VolumeGeometry &volume, int targetNodes, const ChainMailParams &params)
{
    m_mail.configure(glm::ivec3(0), glm::dvec3(1.0), params.isValid() ? params : ChainMailParams {});
    setVolume(volume, DeformationGrid::nodeCountsFor(volume, targetNodes));
}

void DeformationEngine::setVolume(const VolumeGeometry &volume, const glm::ivec3 &nodes)
{
    m_volume = volume;
    m_field = DisplacementField(DeformationGrid::clampNodeCounts(nodes), volume.boxSizeMm());
    m_strokes.clear();
    m_materialVolume.reset();
    m_materialTf = TransferFunction();
    m_ctAir = false;
    m_material = NodeMaterial();
    m_userPins.clear();
    m_maxDisplacementBound = 0.0f;
    rebuildMail();
}

void DeformationEngine::setResolution(const glm::ivec3 &nodes)
{
    const glm::ivec3 n = DeformationGrid::clampNodeCounts(nodes);
    if (n == m_field.nodes())
        return;
    m_field = m_field.resampled(n);
    m_userPins.clear(); // they were per node of the old grid
    m_maxDisplacementBound = m_field.maxMagnitude();
    rebuildMail();
}

bool DeformationEngine::setParams(const ChainMailParams &params)
{
    if (!params.isValid())
        return false;
    m_mail.configure(m_field.nodes(), m_field.nodeSpacingMm(), params); // keeps the classes
    updatePins();
    return true;
}

void DeformationEngine::rebuildMail()
{
    m_mail.configure(m_field.nodes(), m_field.nodeSpacingMm(), m_mail.params());
    m_isSeed.assign(std::size_t(m_field.nodeCount()), 0u);
    m_lastSeeds.clear();
    m_strokeSeeds.clear();
    classifyNodes();
    updatePins();
}

void DeformationEngine::setMaterialSource(ConstVolumePtr volume, const TransferFunction &tf)
{
    if (volume && !volume->geometry().sameGrid(m_volume)) {
        qCWarning(lcDeform) << "material volume does not match the deformed volume's grid; using uniform soft tissue";
        volume.reset();
    }
    const bool rescan = volume != m_materialVolume || m_material.nodes() != m_field.nodes();
    m_materialVolume = std::move(volume);
    m_materialTf = tf;
    m_ctAir = m_materialVolume && NodeMaterial::isCt(*m_materialVolume);
    if (rescan)
        m_material = NodeMaterial();
    classifyNodes();
}

void DeformationEngine::classifyNodes()
{
    if (!m_materialVolume || m_field.isEmpty()) {
        m_mail.setClasses({});
        m_mail.setSolid({});
        return;
    }
    if (m_material.isEmpty() || m_material.nodes() != m_field.nodes())
        m_material.build(*m_materialVolume, m_field.nodes());
    m_mail.setClasses(m_material.classify(m_materialTf, m_ctAir));
    m_mail.setSolid(m_material.solid(m_materialTf, m_ctAir));
}

bool DeformationEngine::isTissueAt(const glm::dvec3 &restBoxMm) const
{
    if (!m_materialVolume)
        return true;
    const double v = m_materialVolume->sampleLinear(DeformationGrid::indexFromBoxMm(m_volume, restBoxMm));
    return NodeMaterial::isTissueValue(v, m_materialTf, m_ctAir);
}

DeformationEngine::Contact DeformationEngine::contact(const glm::dvec3 &centre, double radiusMm) const
{
    Contact c;
    if (!(radiusMm > 0.0))
        return c;
    // Sample points on a lattice through the sphere, each taken back to its rest position by fixed-point
    // iteration (the field's limits keep it a contraction; a contact test needs no better than a voxel).
    const glm::dvec3 sp = m_volume.spacing;
    const double step = std::max({ std::min({ sp.x, sp.y, sp.z }), radiusMm / 10.0, 0.25 });
    const int n = int(std::ceil(radiusMm / step));
    const glm::dvec3 box = m_volume.boxSizeMm();
    int hits = 0;
    for (int k = -n; k <= n; ++k)
        for (int j = -n; j <= n; ++j)
            for (int i = -n; i <= n; ++i) {
                const glm::dvec3 d = glm::dvec3(i, j, k) * step;
                if (glm::dot(d, d) > radiusMm * radiusMm)
                    continue;
                const glm::dvec3 y = centre + d;
                if (glm::any(glm::lessThan(y, glm::dvec3(0.0))) || glm::any(glm::greaterThan(y, box)))
                    continue;
                glm::dvec3 x = y;
                for (int it = 0; it < 12; ++it)
                    x = y - m_field.sample(x);
                if (!isTissueAt(x))
                    continue;
                c.meanOffset += d;
                ++hits;
            }
    if (hits > 0) {
        c.touching = true;
        c.meanOffset /= double(hits);
    }
    return c;
}

void DeformationEngine::setPinnedNodes(std::vector<std::uint8_t> pinned)
{
    m_userPins = pinned.size() == std::size_t(m_field.nodeCount()) ? std::move(pinned) : std::vector<std::uint8_t> {};
    updatePins();
}

void DeformationEngine::updatePins()
{
    m_mail.setPinned(m_userPins); // the box faces are ChainMail's own (ChainMailParams::pinBorder)
}

double DeformationEngine::grabWeight(double d, double r)
{
    if (!(r > 0.0) || d >= r)
        return 0.0;
    const double q = 1.0 - (d / r) * (d / r);
    return q * q;
}

DeformationDelta DeformationEngine::grab(
    const glm::dvec3 &point, double radiusMm, const glm::dvec3 &dragMm, double influenceMm)
{
    if (m_field.isEmpty() || !std::isfinite(radiusMm) || !std::isfinite(point.x + point.y + point.z)
        || !std::isfinite(dragMm.x + dragMm.y + dragMm.z))
        return {};
    const glm::dvec3 h = m_field.nodeSpacingMm();
    // A radius below the node spacing would grab no node at all, or depend on where the nodes happen to be.
    const double r = std::max(radiusMm, std::max({ h.x, h.y, h.z }));
    const glm::ivec3 n = m_field.nodes();
    const glm::ivec3 lo = glm::clamp(glm::ivec3(glm::ceil((point - r) / h)), glm::ivec3(0), n - 1);
    const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((point + r) / h)), glm::ivec3(0), n - 1);
    struct Node
    {
        std::int64_t index;
        double weight;
    };
    Stroke stroke { Stroke::Kind::Grab, point, dragMm, radiusMm };
    stroke.influence = influenceMm < 0.0 ? defaultInfluenceMm(radiusMm) : influenceMm;
    anchorFor(point, radiusMm, stroke.influence);
    std::vector<Node> region;
    const bool grabbedBone = m_materialVolume && isTissueAt(point)
        && NodeMaterial::classOfTissue(m_materialTf.sampleStiffness(
               m_materialVolume->sampleLinear(DeformationGrid::indexFromBoxMm(m_volume, point))))
            == TissueClass::Bone;
    for (int c = lo.z; c <= hi.z; ++c)
        for (int b = lo.y; b <= hi.y; ++b)
            for (int a = lo.x; a <= hi.x; ++a) {
                const double w = grabWeight(glm::length(m_field.nodeRestPosition(a, b, c) - point), r);
                // Air is not held by the probe: it only follows the tissue it touches. Nor is bone, unless bone
                // is what was grabbed: soft tissue slides over it, bone moves only as one body.
                const TissueClass cls = nodeClass(m_field.nodeIndex(a, b, c));
                if (w > 0.0 && cls != TissueClass::Void && (cls != TissueClass::Bone || grabbedBone)
                    && !m_mail.isPinned(m_field.nodeIndex(a, b, c)))
                    region.push_back({ m_field.nodeIndex(a, b, c), w });
            }
    // The grabbed material point follows the drag exactly, whatever the node spacing: the eight corners of its
    // cell are raised by the least common amount delta (capped at the full drag) for which they interpolate to 1
    // there; the other nodes keep the falloff. (Scaling the whole falloff up instead flattens its top into a
    // plateau that reaches the anchored surroundings sooner; setting the corners to 1 widens it on coarse grids.)
    const glm::dvec3 gp = glm::clamp(point / h, glm::dvec3(0.0), glm::dvec3(n - 1));
    const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(gp)), n - 2);
    const glm::dvec3 fp = gp - glm::dvec3(i0);
    std::vector<std::pair<Node *, double>> corners; // with their trilinear weight at the point
    for (Node &nd : region) {
        const glm::ivec3 c(int(nd.index % n.x), int((nd.index / n.x) % n.y), int(nd.index / (std::int64_t(n.x) * n.y)));
        if (!glm::all(glm::greaterThanEqual(c, i0)) || !glm::all(glm::lessThanEqual(c, i0 + 1)))
            continue;
        const glm::dvec3 o(c - i0);
        const glm::dvec3 bw = glm::mix(1.0 - fp, fp, o);
        corners.push_back({ &nd, bw.x * bw.y * bw.z });
    }
    auto atPoint = [&](double delta) {
        double sum = 0.0;
        for (const auto &[nd, bw] : corners)
            sum += bw * std::min(1.0, nd->weight + delta);
        return sum;
    };
    double target = 0.0;
    for (const auto &cw : corners)
        target += cw.second; // 1 when every corner holds tissue; less where some are air (they are not held)
    if (atPoint(0.0) < target - 1e-9) {
        double lo = 0.0, hi = 1.0;
        for (int i = 0; i < 30; ++i)
            (atPoint(0.5 * (lo + hi)) < target ? lo : hi) = 0.5 * (lo + hi);
        for (auto &[nd, bw] : corners)
            nd->weight = std::min(1.0, nd->weight + hi);
    }
    auto makeSeeds = [&](double scale) {
        std::vector<ChainMail::Seed> seeds;
        seeds.reserve(region.size());
        for (const Node &nd : region)
            seeds.push_back({ nd.index, m_field.at(nd.index) + glm::vec3(scale * nd.weight * dragMm) });
        return seeds;
    };
    return runOperation(makeSeeds, stroke);
}

std::vector<ChainMail::Seed> DeformationEngine::pushSeeds(
    const glm::dvec3 &centre, double radiusMm, const glm::dvec3 &direction) const
{
    std::vector<ChainMail::Seed> seeds;
    const Contact touch = contact(centre, radiusMm);
    if (!touch.touching)
        return seeds; // a sphere in air carries no force
    const glm::dvec3 h = m_field.nodeSpacingMm();
    const glm::ivec3 n = m_field.nodes();
    // A node inside the sphere now sits within |u| of its rest position, so only this rest box can hold one.
    const double reach = radiusMm + double(m_maxDisplacementBound) + 1e-6;
    const glm::ivec3 lo = glm::clamp(glm::ivec3(glm::ceil((centre - reach) / h)), glm::ivec3(0), n - 1);
    const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((centre + reach) / h)), glm::ivec3(0), n - 1);
    // Nodes leave ahead of the probe when it is driven along `direction`; otherwise along the direction from the
    // centre to the tissue in the sphere, so that the tissue is pressed in rather than split, and radially when
    // the sphere is buried (the tissue surrounds the centre).
    const bool driven = glm::length(direction) > 1e-9;
    const bool radial = !driven && glm::length(touch.meanOffset) < 0.25 * radiusMm;
    const glm::dvec3 axis = driven ? glm::normalize(direction)
        : radial                   ? glm::dvec3(0.0)
                                   : glm::normalize(touch.meanOffset);
    for (int c = lo.z; c <= hi.z; ++c)
        for (int b = lo.y; b <= hi.y; ++b)
            for (int a = lo.x; a <= hi.x; ++a) {
                const std::int64_t i = m_field.nodeIndex(a, b, c);
                const glm::dvec3 rest = m_field.nodeRestPosition(a, b, c);
                const glm::vec3 cur = m_field.at(i);
                const glm::dvec3 d = rest + glm::dvec3(cur) - centre;
                if (glm::dot(d, d) >= radiusMm * radiusMm || m_mail.isPinned(i))
                    continue; // an anchored node is no seed: the wave finds out whether the push must stop
                // Air behind the sphere's front (seen from the tissue) need not make way: only what lies on
                // the tissue's side of the centre, and tissue anywhere in the sphere.
                if (!radial && glm::dot(d, axis) < 0.0 && nodeClass(i) == TissueClass::Void)
                    continue;
                glm::dvec3 exit;
                if (radial) {
                    const double len = glm::length(d);
                    exit = (len > 1e-9 ? d / len : glm::dvec3(0.0, 0.0, 1.0)) * radiusMm;
                } else {
                    // |d + s*axis| = r, leaving by the nearer side of the chord (by the front when driven).
                    const double da = glm::dot(d, axis);
                    const double root = std::sqrt(std::max(0.0, da * da - glm::dot(d, d) + radiusMm * radiusMm));
                    exit = d + (driven || da >= 0.0 ? -da + root : -da - root) * axis;
                }
                seeds.push_back({ i, glm::vec3(centre + exit - rest) });
            }
    return seeds;
}

DeformationDelta DeformationEngine::push(const glm::dvec3 &centre, double radiusMm, double influenceMm,
    const glm::dvec3 &direction, const std::optional<glm::dvec3> &anchorBoxMm)
{
    if (m_field.isEmpty() || !(radiusMm > 0.0) || !std::isfinite(radiusMm)
        || !std::isfinite(centre.x + centre.y + centre.z))
        return {};
    const glm::dvec3 along = glm::length(direction) > 1e-9 ? glm::normalize(direction) : glm::dvec3(0.0);
    Stroke stroke { Stroke::Kind::Push, centre, along, radiusMm };
    stroke.influence = influenceMm < 0.0 ? defaultInfluenceMm(radiusMm) : influenceMm;
    anchorFor(anchorBoxMm ? *anchorBoxMm : centre, radiusMm, stroke.influence);
    // The seeds for every scale come from the field before the operation; follow-ups from the current one.
    const DisplacementField *f = &m_field;
    const std::vector<ChainMail::Seed> full = pushSeeds(centre, radiusMm, along);
    auto makeSeeds = [&](double scale) {
        std::vector<ChainMail::Seed> seeds = full;
        for (ChainMail::Seed &s : seeds)
            s.target = f->at(s.node) + float(scale) * (s.target - f->at(s.node));
        return seeds;
    };
    auto followUp = [&] { return pushSeeds(centre, radiusMm, along); };
    return runOperation(makeSeeds, stroke, followUp);
}

DeformationDelta DeformationEngine::runOperation(
    const SeedMaker &makeSeeds, const Stroke &stroke, const FollowUp &followUp)
{
    m_recorder.begin(m_field.nodeCount());
    std::vector<ChainMail::Seed> seeds = makeSeeds(1.0);
    double scale = 1.0;
    bool moved = true; // whether the field may have changed
    // The seed asked to move farthest: how much of its move it made says how far the operation got.
    std::size_t lead = 0;
    for (std::size_t i = 1; i < seeds.size(); ++i)
        if (glm::length(seeds[i].target - m_field.at(seeds[i].node))
            > glm::length(seeds[lead].target - m_field.at(seeds[lead].node)))
            lead = i;
    const glm::vec3 leadStart = seeds.empty() ? glm::vec3(0.0f) : m_field.at(seeds[lead].node);
    if (m_mail.solve(m_field, seeds, m_recorder)) {
        if (!seeds.empty()) {
            const glm::dvec3 want(seeds[lead].target - leadStart);
            const glm::dvec3 got(m_field.at(seeds[lead].node) - leadStart);
            const double ww = glm::dot(want, want);
            // Seeds stopped short where held nodes would have moved (saturation): below 1, the ring says so.
            const double f = ww > 0.0 ? std::clamp(glm::dot(got, want) / ww, 0.0, 1.0) : 1.0;
            scale = f > 0.999 ? 1.0 : f;
        }
    } else {
        // The limit could not be found (see ChainMail::solve): the largest fraction of the whole operation that
        // leaves the held nodes be.
        m_recorder.restore(m_field);
        double ok = 0.0, bad = 1.0;
        for (int i = 0; i < pinBisectionSteps; ++i) {
            const double mid = 0.5 * (ok + bad);
            seeds = makeSeeds(mid);
            const bool fine = m_mail.solve(m_field, seeds, m_recorder);
            m_recorder.restore(m_field);
            (fine ? ok : bad) = mid;
        }
        scale = ok;
        seeds = makeSeeds(scale);
        if (scale > 0.0 && !m_mail.solve(m_field, seeds, m_recorder)) {
            m_recorder.restore(m_field);
            scale = 0.0;
        }
        moved = scale > 0.0;
    }
    for (int round = 0; followUp && scale == 1.0 && round < 3; ++round) {
        std::vector<ChainMail::Seed> more = followUp();
        if (more.empty())
            break;
        // Keep what the operation has reached so far, in case pinned nodes refuse the follow-up.
        const std::size_t kept = m_recorder.touched().size();
        std::vector<glm::vec3> sofar(kept);
        for (std::size_t i = 0; i < kept; ++i)
            sofar[i] = m_field.at(m_recorder.touched()[i].node);
        if (m_mail.solve(m_field, more, m_recorder)) {
            seeds.insert(seeds.end(), more.begin(), more.end());
            continue;
        }
        const std::vector<NodeDelta> &t = m_recorder.touched();
        for (std::size_t i = 0; i < t.size(); ++i)
            m_field.set(t[i].node, i < kept ? sofar[i] : t[i].before);
        break;
    }
    // settle() keeps the seeds of the last operation that moved anything: a saturated step (scale 0) leaves
    // the probe where the previous one held the tissue.
    if (moved && !seeds.empty()) {
        m_lastSeeds.clear();
        for (const ChainMail::Seed &s : seeds) {
            m_lastSeeds.push_back(s.node);
            m_strokeSeeds.push_back(s.node);
        }
    }
    if (m_mail.params().relaxIterations > 0 && moved) {
        std::vector<std::int64_t> nodes;
        for (const NodeDelta &d : m_recorder.touched())
            nodes.push_back(d.node);
        relaxTouched(m_mail.params().relaxIterations, nodes);
    }
    m_mail.setAnchor(glm::dvec3(0.0), 0.0);
    DeformationDelta delta = m_recorder.finish(m_field);
    for (const NodeDelta &d : delta.nodes)
        m_maxDisplacementBound = std::max(m_maxDisplacementBound, glm::length(d.after));
    delta.stroke = stroke;
    delta.hasStroke = true;
    delta.appliedScale = scale;
    m_strokes.append(stroke);
    m_field.touch(delta.dirtyMin, delta.dirtyMax);
    return delta;
}

void DeformationEngine::anchorFor(const glm::dvec3 &point, double radiusMm, double influenceMm)
{
    // Never closer than the probe's own reach plus two links, or the probe would pin itself.
    const glm::dvec3 hs = m_field.nodeSpacingMm();
    const double influence
        = influenceMm > 0.0 ? std::max(influenceMm, radiusMm + 2.0 * std::max({ hs.x, hs.y, hs.z })) : 0.0;
    m_mail.setAnchor(point, influence);
    m_lastAnchor = point;
    m_lastInfluence = influence;
}

void DeformationEngine::relaxTouched(int iterations, const std::vector<std::int64_t> &nodes)
{
    for (std::int64_t n : m_lastSeeds)
        m_isSeed[std::size_t(n)] = 1u;
    std::vector<std::uint8_t> fixed(nodes.size());
    for (std::size_t i = 0; i < nodes.size(); ++i)
        fixed[i] = m_isSeed[std::size_t(nodes[i])];
    for (std::int64_t n : m_lastSeeds)
        m_isSeed[std::size_t(n)] = 0u;
    m_mail.relax(m_field, nodes, fixed, iterations, m_recorder);
}

DeformationDelta DeformationEngine::settle(const std::vector<std::int64_t> &nodes)
{
    if (m_field.isEmpty() || nodes.empty() || m_mail.params().settleIterations <= 0)
        return {}; // nothing to settle: no log entry either
    m_recorder.begin(m_field.nodeCount());
    std::vector<std::int64_t> valid;
    valid.reserve(nodes.size());
    for (std::int64_t n : nodes)
        if (n >= 0 && n < m_field.nodeCount())
            valid.push_back(n);
    m_mail.setAnchor(m_lastAnchor, m_lastInfluence);
    // Every node the probe held during the stroke stays where it left it: relaxing them too would let the dent
    // spring back (a push holds different nodes at each step of its sweep).
    m_lastSeeds.swap(m_strokeSeeds);
    relaxTouched(m_mail.params().settleIterations, valid);
    m_lastSeeds.swap(m_strokeSeeds);
    m_strokeSeeds.clear();
    m_mail.setAnchor(glm::dvec3(0.0), 0.0);
    DeformationDelta delta = m_recorder.finish(m_field);
    for (const NodeDelta &d : delta.nodes)
        m_maxDisplacementBound = std::max(m_maxDisplacementBound, glm::length(d.after));
    delta.stroke = Stroke { Stroke::Kind::Settle, glm::dvec3(0.0), glm::dvec3(0.0), 0.0 };
    delta.hasStroke = true;
    m_strokes.append(delta.stroke);
    m_field.touch(delta.dirtyMin, delta.dirtyMax);
    return delta;
}

DeformationDelta DeformationEngine::reset()
{
    DeformationDelta delta;
    const glm::ivec3 n = m_field.nodes();
    glm::ivec3 lo(n), hi(-1);
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const std::int64_t i = m_field.nodeIndex(a, b, c);
                if (m_field.at(i) == glm::vec3(0.0f))
                    continue;
                delta.nodes.push_back({ i, m_field.at(i), glm::vec3(0.0f) });
                m_field.set(i, glm::vec3(0.0f));
                lo = glm::min(lo, glm::ivec3(a, b, c));
                hi = glm::max(hi, glm::ivec3(a, b, c));
            }
    if (!delta.nodes.empty()) {
        delta.dirtyMin = lo;
        delta.dirtyMax = hi;
    }
    delta.stroke = Stroke { Stroke::Kind::Reset, glm::dvec3(0.0), glm::dvec3(0.0), 0.0 };
    delta.hasStroke = true;
    m_strokes.append(delta.stroke);
    m_field.touch(lo, hi);
    return delta;
}

void DeformationEngine::apply(const DeformationDelta &delta)
{
    for (const NodeDelta &d : delta.nodes) {
        if (d.node >= 0 && d.node < m_field.nodeCount()) {
            m_field.set(d.node, d.after);
            m_maxDisplacementBound = std::max(m_maxDisplacementBound, glm::length(d.after));
        }
    }
    if (delta.hasStroke)
        m_strokes.append(delta.stroke);
    touchNodesOf(delta);
}

void DeformationEngine::revert(const DeformationDelta &delta)
{
    for (const NodeDelta &d : delta.nodes) {
        if (d.node >= 0 && d.node < m_field.nodeCount()) {
            m_field.set(d.node, d.before);
            m_maxDisplacementBound = std::max(m_maxDisplacementBound, glm::length(d.before));
        }
    }
    if (delta.hasStroke)
        m_strokes.removeLast(delta.stroke);
    touchNodesOf(delta);
}

// The box of the delta's own nodes (not its recorded dirty box: a delta read back from elsewhere must not be
// trusted to carry the right one).
void DeformationEngine::touchNodesOf(const DeformationDelta &delta)
{
    const glm::ivec3 n = m_field.nodes();
    glm::ivec3 lo(n), hi(-1);
    for (const NodeDelta &d : delta.nodes) {
        if (d.node < 0 || d.node >= m_field.nodeCount())
            continue;
        const glm::ivec3 c(int(d.node % n.x), int((d.node / n.x) % n.y), int(d.node / (std::int64_t(n.x) * n.y)));
        lo = glm::min(lo, c);
        hi = glm::max(hi, c);
    }
    m_field.touch(lo, hi);
}

DeformationState DeformationEngine::state() const
{
    return DeformationState { m_volume, m_field, m_mail.params(), m_strokes };
}

bool DeformationEngine::setState(DeformationState state, QString *error)
{
    auto fail = [&](const QString &why) {
        if (error)
            *error = why;
        return false;
    };
    if (!state.volume.sameGrid(m_volume)) {
        const auto dims = [](const VolumeGeometry &g) {
            return QStringLiteral("%1x%2x%3 voxels of %4x%5x%6 mm at (%7, %8, %9)")
                .arg(g.dims.x)
                .arg(g.dims.y)
                .arg(g.dims.z)
                .arg(g.spacing.x)
                .arg(g.spacing.y)
                .arg(g.spacing.z)
                .arg(g.origin.x)
                .arg(g.origin.y)
                .arg(g.origin.z);
        };
        return fail(QStringLiteral("the deformation was made for a volume of %1, but this volume is %2")
                        .arg(dims(state.volume), dims(m_volume)));
    }
    const glm::ivec3 n = state.field.nodes();
    if (DeformationGrid::clampNodeCounts(n) != n || state.field.values().size() != std::size_t(state.field.nodeCount()))
        return fail(QStringLiteral("the deformation grid %1x%2x%3 is outside 4..128 nodes per axis")
                        .arg(n.x)
                        .arg(n.y)
                        .arg(n.z));
    if (glm::any(glm::greaterThan(glm::abs(state.field.boxSizeMm() - m_volume.boxSizeMm()), glm::dvec3(1e-4))))
        return fail(QStringLiteral("the deformation grid does not span the volume box"));
    if (!state.params.isValid())
        return fail(QStringLiteral("the ChainMail parameters are out of range"));
    for (const glm::vec3 &u : state.field.values())
        if (!std::isfinite(u.x) || !std::isfinite(u.y) || !std::isfinite(u.z))
            return fail(QStringLiteral("the displacement field holds non-finite values"));
    m_field = std::move(state.field);
    m_strokes = std::move(state.strokes);
    m_userPins.clear();
    m_mail.configure(m_field.nodes(), m_field.nodeSpacingMm(), state.params);
    m_isSeed.assign(std::size_t(m_field.nodeCount()), 0u);
    m_lastSeeds.clear();
    m_strokeSeeds.clear();
    classifyNodes();
    updatePins();
    m_maxDisplacementBound = m_field.maxMagnitude();
    m_field.touch();
    return true;
}

} // namespace palpate
