// SPDX-License-Identifier: MIT
#include "core/deform/deformationengine.h"

#include "core/deform/deformationgrid.h"

#include <QLoggingCategory>

#include <algorithm>
#include <cmath>

Q_LOGGING_CATEGORY(lcDeform, "palpate.deform")

namespace palpate {

namespace {
// How many halvings of an operation to try when pinned nodes stop it at full strength.
constexpr int pinBisectionSteps = 10;
} // namespace

DeformationEngine::DeformationEngine() = default;

DeformationEngine::DeformationEngine(const VolumeGeometry &volume, int targetNodes, const ChainMailParams &params)
{
    m_mail.configure(glm::ivec3(0), glm::dvec3(1.0), params.isValid() ? params : ChainMailParams{});
    setVolume(volume, DeformationGrid::nodeCountsFor(volume, targetNodes));
}

void DeformationEngine::setVolume(const VolumeGeometry &volume, const glm::ivec3 &nodes)
{
    m_volume = volume;
    m_field = DisplacementField(DeformationGrid::clampNodeCounts(nodes), volume.boxSizeMm());
    m_strokes.clear();
    m_stiffnessVolume.reset();
    m_stiffnessTf = TransferFunction();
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
    const std::vector<float> stiffness = m_mail.stiffnessValues();
    m_mail.configure(m_field.nodes(), m_field.nodeSpacingMm(), params);
    m_mail.setStiffness(stiffness);
    updatePins();
    return true;
}

void DeformationEngine::rebuildMail()
{
    m_mail.configure(m_field.nodes(), m_field.nodeSpacingMm(), m_mail.params());
    m_isSeed.assign(std::size_t(m_field.nodeCount()), 0u);
    sampleStiffness();
    updatePins();
}

void DeformationEngine::setStiffnessSource(ConstVolumePtr volume, const TransferFunction &tf)
{
    m_stiffnessVolume = std::move(volume);
    m_stiffnessTf = TransferFunction();
    m_stiffnessTf.setStiffnessCurve(tf.stiffnessCurve());
    sampleStiffness();
}

void DeformationEngine::sampleStiffness()
{
    if (!m_stiffnessVolume || m_stiffnessTf.stiffnessCurve().empty() || m_field.isEmpty()) {
        m_mail.setStiffness({});
        return;
    }
    if (!m_stiffnessVolume->geometry().sameGrid(m_volume)) {
        qCWarning(lcDeform) << "stiffness volume does not match the deformed volume's grid; using uniform stiffness";
        m_mail.setStiffness({});
        return;
    }
    const glm::ivec3 n = m_field.nodes();
    std::vector<float> s(std::size_t(m_field.nodeCount()));
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a) {
                const glm::dvec3 index = DeformationGrid::indexFromBoxMm(m_volume, m_field.nodeRestPosition(a, b, c));
                s[std::size_t(m_field.nodeIndex(a, b, c))] = float(m_stiffnessTf.sampleStiffness(m_stiffnessVolume->sampleLinear(index)));
            }
    m_mail.setStiffness(std::move(s));
}

void DeformationEngine::setPinnedNodes(std::vector<std::uint8_t> pinned)
{
    m_userPins = pinned.size() == std::size_t(m_field.nodeCount()) ? std::move(pinned) : std::vector<std::uint8_t>{};
    updatePins();
}

void DeformationEngine::updatePins()
{
    if (!m_mail.params().pinBorder) {
        m_mail.setPinned(m_userPins);
        return;
    }
    const glm::ivec3 n = m_field.nodes();
    std::vector<std::uint8_t> p = m_userPins.empty() ? std::vector<std::uint8_t>(std::size_t(m_field.nodeCount()), 0u) : m_userPins;
    for (int c = 0; c < n.z; ++c)
        for (int b = 0; b < n.y; ++b)
            for (int a = 0; a < n.x; ++a)
                if (a == 0 || b == 0 || c == 0 || a == n.x - 1 || b == n.y - 1 || c == n.z - 1)
                    p[std::size_t(m_field.nodeIndex(a, b, c))] = 1u;
    m_mail.setPinned(std::move(p));
}

double DeformationEngine::grabWeight(double d, double r)
{
    if (!(r > 0.0) || d >= r)
        return 0.0;
    const double q = 1.0 - (d / r) * (d / r);
    return q * q;
}

DeformationDelta DeformationEngine::grab(const glm::dvec3 &point, double radiusMm, const glm::dvec3 &dragMm)
{
    if (m_field.isEmpty() || !std::isfinite(radiusMm) || !std::isfinite(point.x + point.y + point.z)
        || !std::isfinite(dragMm.x + dragMm.y + dragMm.z))
        return {};
    const glm::dvec3 h = m_field.nodeSpacingMm();
    // A radius below the node spacing would grab no node at all, or depend on where the nodes happen to be.
    const double r = std::max(radiusMm, std::max({h.x, h.y, h.z}));
    const glm::ivec3 n = m_field.nodes();
    const glm::ivec3 lo = glm::clamp(glm::ivec3(glm::ceil((point - r) / h)), glm::ivec3(0), n - 1);
    const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((point + r) / h)), glm::ivec3(0), n - 1);
    struct Node
    {
        std::int64_t index;
        double weight;
    };
    std::vector<Node> region;
    for (int c = lo.z; c <= hi.z; ++c)
        for (int b = lo.y; b <= hi.y; ++b)
            for (int a = lo.x; a <= hi.x; ++a) {
                const double w = grabWeight(glm::length(m_field.nodeRestPosition(a, b, c) - point), r);
                if (w > 0.0)
                    region.push_back({m_field.nodeIndex(a, b, c), w});
            }
    // Scale the falloff so that it interpolates to 1 at the grabbed point: the material point then follows
    // the drag exactly whatever the node spacing, instead of by the falloff at the nearest nodes.
    const glm::dvec3 g = glm::clamp(point / h, glm::dvec3(0.0), glm::dvec3(n - 1));
    const glm::ivec3 i0 = glm::min(glm::ivec3(glm::floor(g)), n - 2);
    const glm::dvec3 f = g - glm::dvec3(i0);
    double atPoint = 0.0;
    for (int corner = 0; corner < 8; ++corner) {
        const glm::ivec3 o(corner & 1, (corner >> 1) & 1, (corner >> 2) & 1);
        const glm::dvec3 b = glm::mix(1.0 - f, f, glm::dvec3(o));
        atPoint += b.x * b.y * b.z * grabWeight(glm::length(m_field.nodeRestPosition(i0.x + o.x, i0.y + o.y, i0.z + o.z) - point), r);
    }
    if (atPoint > 1e-6)
        for (Node &nd : region)
            nd.weight = std::min(1.0, nd.weight / atPoint);
    auto makeSeeds = [&](double scale) {
        std::vector<ChainMail::Seed> seeds;
        seeds.reserve(region.size());
        for (const Node &nd : region)
            seeds.push_back({nd.index, m_field.at(nd.index) + glm::vec3(scale * nd.weight * dragMm)});
        return seeds;
    };
    return runOperation(makeSeeds, Stroke{Stroke::Kind::Grab, point, dragMm, radiusMm});
}

std::vector<ChainMail::Seed> DeformationEngine::pushSeeds(const glm::dvec3 &centre, double radiusMm, double scale) const
{
    const glm::dvec3 h = m_field.nodeSpacingMm();
    const glm::ivec3 n = m_field.nodes();
    // A node inside the sphere now sits within |u| of its rest position, so only this rest box can hold one.
    const double reach = radiusMm + double(m_maxDisplacementBound) + 1e-6;
    const glm::ivec3 lo = glm::clamp(glm::ivec3(glm::ceil((centre - reach) / h)), glm::ivec3(0), n - 1);
    const glm::ivec3 hi = glm::clamp(glm::ivec3(glm::floor((centre + reach) / h)), glm::ivec3(0), n - 1);
    struct Inside
    {
        std::int64_t index;
        glm::dvec3 rest, offset; // offset: deformed position - centre
    };
    std::vector<Inside> inside;
    glm::dvec3 mean(0.0);
    for (int c = lo.z; c <= hi.z; ++c)
        for (int b = lo.y; b <= hi.y; ++b)
            for (int a = lo.x; a <= hi.x; ++a) {
                const std::int64_t i = m_field.nodeIndex(a, b, c);
                const glm::dvec3 rest = m_field.nodeRestPosition(a, b, c);
                const glm::dvec3 d = rest + glm::dvec3(m_field.at(i)) - centre;
                if (glm::dot(d, d) >= radiusMm * radiusMm)
                    continue;
                inside.push_back({i, rest, d});
                mean += d;
            }
    std::vector<ChainMail::Seed> seeds;
    if (inside.empty())
        return seeds;
    mean /= double(inside.size());
    const bool radial = glm::length(mean) < 0.25 * radiusMm;
    const glm::dvec3 axis = radial ? glm::dvec3(0.0) : glm::normalize(mean);
    for (const Inside &in : inside) {
        glm::dvec3 exit;
        if (radial) {
            const double len = glm::length(in.offset);
            exit = (len > 1e-9 ? in.offset / len : glm::dvec3(0.0, 0.0, 1.0)) * radiusMm;
        } else {
            // |d + s*axis| = r, leaving by the nearer side of the chord.
            const double da = glm::dot(in.offset, axis);
            const double root = std::sqrt(std::max(0.0, da * da - glm::dot(in.offset, in.offset) + radiusMm * radiusMm));
            exit = in.offset + (da >= 0.0 ? -da + root : -da - root) * axis;
        }
        const glm::vec3 cur = m_field.at(in.index);
        const glm::vec3 target(centre + exit - in.rest);
        seeds.push_back({in.index, cur + float(scale) * (target - cur)});
    }
    return seeds;
}

DeformationDelta DeformationEngine::push(const glm::dvec3 &centre, double radiusMm)
{
    if (m_field.isEmpty() || !(radiusMm > 0.0) || !std::isfinite(radiusMm) || !std::isfinite(centre.x + centre.y + centre.z))
        return {};
    // The seeds for every scale come from the field before the operation; follow-ups from the current one.
    const DisplacementField *f = &m_field;
    const std::vector<ChainMail::Seed> full = pushSeeds(centre, radiusMm, 1.0);
    auto makeSeeds = [&](double scale) {
        std::vector<ChainMail::Seed> seeds = full;
        for (ChainMail::Seed &s : seeds)
            s.target = f->at(s.node) + float(scale) * (s.target - f->at(s.node));
        return seeds;
    };
    auto followUp = [&] { return pushSeeds(centre, radiusMm, 1.0); };
    return runOperation(makeSeeds, Stroke{Stroke::Kind::Push, centre, glm::dvec3(0.0), radiusMm}, followUp);
}

DeformationDelta DeformationEngine::runOperation(const SeedMaker &makeSeeds, const Stroke &stroke, const FollowUp &followUp)
{
    m_recorder.begin(m_field.nodeCount());
    std::vector<ChainMail::Seed> seeds = makeSeeds(1.0);
    double scale = 1.0;
    if (!m_mail.solve(m_field, seeds, m_recorder)) {
        // Pinned nodes would have to move: find the largest fraction of the operation that leaves them be.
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
    if (m_mail.params().relaxIterations > 0 && scale > 0.0) {
        std::vector<std::int64_t> nodes;
        for (const NodeDelta &d : m_recorder.touched())
            nodes.push_back(d.node);
        for (const ChainMail::Seed &s : seeds)
            m_isSeed[std::size_t(s.node)] = 1u;
        std::vector<std::uint8_t> fixed(nodes.size());
        for (std::size_t i = 0; i < nodes.size(); ++i)
            fixed[i] = m_isSeed[std::size_t(nodes[i])];
        for (const ChainMail::Seed &s : seeds)
            m_isSeed[std::size_t(s.node)] = 0u;
        m_mail.relax(m_field, nodes, fixed, m_mail.params().relaxIterations, m_recorder);
    }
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
                delta.nodes.push_back({i, m_field.at(i), glm::vec3(0.0f)});
                m_field.set(i, glm::vec3(0.0f));
                lo = glm::min(lo, glm::ivec3(a, b, c));
                hi = glm::max(hi, glm::ivec3(a, b, c));
            }
    if (!delta.nodes.empty()) {
        delta.dirtyMin = lo;
        delta.dirtyMax = hi;
    }
    delta.stroke = Stroke{Stroke::Kind::Reset, glm::dvec3(0.0), glm::dvec3(0.0), 0.0};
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
    return DeformationState{m_volume, m_field, m_mail.params(), m_strokes};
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
                .arg(g.dims.x).arg(g.dims.y).arg(g.dims.z)
                .arg(g.spacing.x).arg(g.spacing.y).arg(g.spacing.z)
                .arg(g.origin.x).arg(g.origin.y).arg(g.origin.z);
        };
        return fail(QStringLiteral("the deformation was made for a volume of %1, but this volume is %2")
                        .arg(dims(state.volume), dims(m_volume)));
    }
    const glm::ivec3 n = state.field.nodes();
    if (DeformationGrid::clampNodeCounts(n) != n || state.field.values().size() != std::size_t(state.field.nodeCount()))
        return fail(QStringLiteral("the deformation grid %1x%2x%3 is outside 4..128 nodes per axis").arg(n.x).arg(n.y).arg(n.z));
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
    sampleStiffness();
    updatePins();
    m_maxDisplacementBound = m_field.maxMagnitude();
    m_field.touch();
    return true;
}

} // namespace palpate
