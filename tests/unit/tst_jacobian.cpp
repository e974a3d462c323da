// SPDX-License-Identifier: MIT
// The Jacobian of φ = X + u(X) on the node grid: exact for affine fields, 1 for the zero field, ≤ 0 where a
// field folds the tissue over.
#include "core/deform/jacobian.h"

#include <QtTest>

using namespace palpate;

namespace {

DisplacementField affineField(const glm::dmat3 &a, const glm::dvec3 &b)
{
    DisplacementField f(glm::ivec3(6, 5, 7), glm::dvec3(50.0, 40.0, 60.0));
    for (int c = 0; c < f.nodes().z; ++c)
        for (int bb = 0; bb < f.nodes().y; ++bb)
            for (int aa = 0; aa < f.nodes().x; ++aa)
                f.set(f.nodeIndex(aa, bb, c), glm::vec3(a * f.nodeRestPosition(aa, bb, c) + b));
    f.touch();
    return f;
}

} // namespace

class TestJacobian : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void zeroFieldIsIdentity()
    {
        const DisplacementField f(glm::ivec3(8), glm::dvec3(30.0));
        const glm::dmat3 j = Jacobian::at(f, glm::dvec3(11.0, 3.5, 29.0));
        for (int c = 0; c < 3; ++c)
            for (int r = 0; r < 3; ++r)
                QCOMPARE(j[c][r], c == r ? 1.0 : 0.0);
        QCOMPARE(Jacobian::minimumDeterminant(f), 1.0);
        QCOMPARE(Jacobian::minimumDeterminant(DisplacementField()), 1.0);
    }

    void affineFieldIsExact()
    {
        // u = A X + b: trilinear interpolation reproduces it, so J = I + A everywhere.
        glm::dmat3 a(0.0);
        a[0] = glm::dvec3(0.05, -0.02, 0.01); // column 0: ∂u/∂x
        a[1] = glm::dvec3(0.03, 0.10, -0.04);
        a[2] = glm::dvec3(-0.01, 0.02, -0.08);
        const DisplacementField f = affineField(a, glm::dvec3(1.0, -2.0, 0.5));
        const glm::dmat3 expected = glm::dmat3(1.0) + a;
        for (const glm::dvec3 &p : { glm::dvec3(0.0), glm::dvec3(17.3, 22.2, 41.0), glm::dvec3(50.0, 40.0, 60.0),
                 glm::dvec3(9.99, 10.0, 10.01) }) {
            const glm::dmat3 j = Jacobian::at(f, p);
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    QVERIFY2(std::abs(j[c][r] - expected[c][r]) < 1e-6,
                        qPrintable(QStringLiteral("J[%1][%2] = %3, expected %4")
                                       .arg(c)
                                       .arg(r)
                                       .arg(j[c][r])
                                       .arg(expected[c][r])));
            QVERIFY(std::abs(Jacobian::determinantAt(f, p) - glm::determinant(expected)) < 1e-6);
        }
        QVERIFY(std::abs(Jacobian::minimumDeterminant(f) - glm::determinant(expected)) < 1e-6);
    }

    void foldIsNonPositive()
    {
        // A uniform compression of 150 % along x mirrors the tissue: det J = 1 - 1.5 < 0.
        glm::dmat3 a(0.0);
        a[0][0] = -1.5;
        const DisplacementField f = affineField(a, glm::dvec3(0.0));
        QVERIFY(Jacobian::determinantAt(f, glm::dvec3(20.0, 20.0, 20.0)) < 0.0);
        QVERIFY(Jacobian::minimumDeterminant(f) < 0.0);

        // One node pushed past its neighbour along x folds only the cells around it.
        DisplacementField local(glm::ivec3(8), glm::dvec3(70.0)); // node spacing 10 mm
        local.set(local.nodeIndex(4, 4, 4), glm::vec3(15.0f, 0.0f, 0.0f));
        local.touch();
        QVERIFY(Jacobian::determinantAt(local, glm::dvec3(45.0, 40.0, 40.0)) <= 0.0);
        QCOMPARE(Jacobian::determinantAt(local, glm::dvec3(5.0, 5.0, 5.0)), 1.0);
        QVERIFY(Jacobian::minimumDeterminant(local) <= 0.0);
    }
};

QTEST_GUILESS_MAIN(TestJacobian)
#include "tst_jacobian.moc"
