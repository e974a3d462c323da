// SPDX-License-Identifier: MIT
// ChainMail's link invariant checked by a walk written here, not by the engine's own maxViolationMm: every pair
// of grid neighbours, every displacement component, against the limits as tissueclass.h defines them (a link
// of rest length h may shorten to h (1 - compression), lengthen to h (1 + stretch) and shear by shear h along
// each other axis, taking the limits of the softer of its two nodes' classes), read back from ChainMail::params() and
// classes(). A field broken by hand shows that the walk can fail.
#include "core/deform/chainmail.h"

#include <QtTest>

#include <algorithm>
#include <cmath>

using namespace palpate;

namespace {

struct Worst
{
    double excessMm = 0.0; // by how much the worst link exceeds its limit (<= 0: all hold)
    QString where;
};

Worst walkLinks(const DisplacementField &f, const ChainMailParams &params, const std::vector<TissueClass> &classes)
{
    const glm::ivec3 n = f.nodes();
    const glm::dvec3 h = f.nodeSpacingMm();
    auto index = [&](int x, int y, int z) { return std::int64_t(x) + std::int64_t(n.x) * (y + std::int64_t(n.y) * z); };
    auto classOf = [&](std::int64_t node) { return classes.empty() ? TissueClass::Soft : classes[std::size_t(node)]; };
    Worst worst;
    worst.excessMm = -1e30;
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x)
                for (int axis = 0; axis < 3; ++axis) {
                    glm::ivec3 b(x, y, z);
                    if (++b[axis] >= n[axis])
                        continue;
                    const std::int64_t from = index(x, y, z), to = index(b.x, b.y, b.z);
                    // The softer end's limits: void < soft < stiff < bone.
                    const LinkLimits l = params.limits(std::min(classOf(from), classOf(to)));
                    for (int c = 0; c < 3; ++c) {
                        const double d = double(f.at(to)[c]) - double(f.at(from)[c]);
                        // Along the link: d lengthens it (stretch) or, negative, shortens it (compression).
                        // Across it: either sign is shear.
                        const double excess = c == axis
                            ? std::max(d - l.stretch * h[axis], -d - l.compression * h[axis])
                            : std::abs(d) - l.shear * h[axis];
                        if (excess > worst.excessMm) {
                            worst.excessMm = excess;
                            worst.where = QStringLiteral("link (%1,%2,%3) +axis %4, component %5: difference %6 mm")
                                              .arg(x)
                                              .arg(y)
                                              .arg(z)
                                              .arg(axis)
                                              .arg(c)
                                              .arg(d);
                        }
                    }
                }
    return worst;
}

double largestMove(const DisplacementField &f)
{
    double m = 0.0;
    for (const glm::vec3 &u : f.values())
        m = std::max(m, double(glm::length(u)));
    return m;
}

// Float rounding of the stored values: each is within half an ulp of the exact solution (|u| < 16 mm here).
constexpr double kRoundingMm = 1e-5;

std::int64_t nodeIndex(const glm::ivec3 &n, const glm::ivec3 &p)
{
    return p.x + std::int64_t(n.x) * (p.y + std::int64_t(n.y) * p.z);
}

std::vector<std::uint8_t> borderPinned(const glm::ivec3 &n)
{
    std::vector<std::uint8_t> pinned(std::size_t(n.x) * n.y * n.z, 0);
    for (int z = 0; z < n.z; ++z)
        for (int y = 0; y < n.y; ++y)
            for (int x = 0; x < n.x; ++x)
                if (x == 0 || y == 0 || z == 0 || x == n.x - 1 || y == n.y - 1 || z == n.z - 1)
                    pinned[std::size_t(nodeIndex(n, { x, y, z }))] = 1;
    return pinned;
}

} // namespace

class TestChainMailLinks : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void linksHoldAfterSolveAndRelax_data()
    {
        QTest::addColumn<bool>("mixed");
        QTest::newRow("soft tissue") << false;
        QTest::newRow("void, soft, stiff and bone") << true;
    }

    void linksHoldAfterSolveAndRelax()
    {
        QFETCH(bool, mixed);
        const glm::ivec3 n(24, 22, 20);
        DisplacementField field(n, glm::dvec3(n - 1) * glm::dvec3(2.0, 2.5, 3.0)); // anisotropic node spacing
        ChainMail mail;
        mail.configure(n, field.nodeSpacingMm(), ChainMailParams {});
        std::vector<TissueClass> classes;
        if (mixed) {
            classes.assign(std::size_t(n.x) * n.y * n.z, TissueClass::Soft);
            for (int z = 0; z < n.z; ++z)
                for (int y = 0; y < n.y; ++y)
                    for (int x = 0; x < n.x; ++x) {
                        TissueClass &c = classes[std::size_t(nodeIndex(n, { x, y, z }))];
                        if (x >= 14 && x <= 17 && y >= 8 && y <= 13 && z >= 4 && z <= 9)
                            c = TissueClass::Bone; // a rigid bar beside the grabs, clear of the pinned faces
                        else if (x >= 3 && x <= 7 && y >= 13 && y <= 18 && z >= 3 && z <= 8)
                            c = TissueClass::Stiff;
                        else if (z >= 14)
                            c = TissueClass::Void; // air above the tissue
                    }
            mail.setClasses(classes);
        }
        mail.setPinned(borderPinned(n));
        QVERIFY(walkLinks(field, mail.params(), mail.classes()).excessMm <= 0.0); // the rest state, trivially

        DeltaRecorder recorder;
        recorder.begin(std::int64_t(n.x) * n.y * n.z);
        // Two grabs that pull the tissue hard in different directions: the solve must saturate links, not break them.
        const std::vector<ChainMail::Seed> seeds = {
            { nodeIndex(n, { 9, 8, 7 }), glm::vec3(3.0f, -2.0f, 1.5f) },
            { nodeIndex(n, { 16, 15, 10 }), glm::vec3(-1.0f, 2.5f, -2.0f) },
        };
        QVERIFY(mail.solve(field, seeds, recorder));
        QVERIFY2(largestMove(field) > 2.5, "the grabs moved nothing: the walk below would prove nothing");
        for (const ChainMail::Seed &s : seeds)
            QVERIFY(glm::length(field.at(s.node) - s.target) < 1e-4f);
        Worst w = walkLinks(field, mail.params(), mail.classes());
        QVERIFY2(w.excessMm <= kRoundingMm,
            qPrintable(QStringLiteral("after solve, %1 mm over: %2").arg(w.excessMm).arg(w.where)));
        QVERIFY2(w.excessMm > -1e-3, "no link is at its limit: the grabs were too small to test saturation");

        std::vector<std::int64_t> moved;
        for (const NodeDelta &d : recorder.touched())
            moved.push_back(d.node);
        mail.relax(field, moved, {}, 16, recorder);
        w = walkLinks(field, mail.params(), mail.classes());
        QVERIFY2(w.excessMm <= kRoundingMm,
            qPrintable(QStringLiteral("after relax, %1 mm over: %2").arg(w.excessMm).arg(w.where)));
    }

    void walkSeesABrokenLink()
    {
        // The walk must report what it exists to find: one node moved by hand past what its links allow.
        const glm::ivec3 n(8, 8, 8);
        DisplacementField field(n, glm::dvec3(14.0));
        const ChainMailParams params;
        const std::int64_t node = nodeIndex(n, { 3, 4, 5 });
        const double h = field.nodeSpacingMm().x;
        const LinkLimits soft = params.limits(TissueClass::Soft);
        // Across the x and z links, y is shear: 0.25 mm too far. Along the y links it lengthens one and shortens
        // the other, which may exceed those limits by more.
        const double shear = soft.shear * h;
        field.set(node, glm::vec3(0.0f, float(shear + 0.25), 0.0f));
        double expected = std::max({ 0.25, shear + 0.25 - soft.stretch * h, shear + 0.25 - soft.compression * h });
        Worst w = walkLinks(field, params, {});
        QVERIFY2(
            std::abs(w.excessMm - expected) < 1e-5, qPrintable(QStringLiteral("%1: %2").arg(w.excessMm).arg(w.where)));
        // Along x: the link from (3,4,5) lengthened 0.5 mm past its stretch, the one to (5,4,5) shortened as much,
        // and the links along y and z sheared by the whole move, which may exceed those limits by more.
        const double stretch = soft.stretch * h;
        field.set(node, glm::vec3(0.0f));
        field.set(nodeIndex(n, { 4, 4, 5 }), glm::vec3(float(stretch + 0.5), 0.0f, 0.0f));
        expected = std::max({ 0.5, stretch + 0.5 - soft.compression * h, stretch + 0.5 - soft.shear * h });
        w = walkLinks(field, params, {});
        QVERIFY2(
            std::abs(w.excessMm - expected) < 1e-5, qPrintable(QStringLiteral("%1: %2").arg(w.excessMm).arg(w.where)));
    }
};

QTEST_APPLESS_MAIN(TestChainMailLinks)
#include "tst_chainmaillinks.moc"
