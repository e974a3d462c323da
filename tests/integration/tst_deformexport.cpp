// SPDX-License-Identifier: MIT
// The ITK / 3D Slicer export of the inverse field, read back by tools no one here wrote: VTK's vtkNrrdReader
// and vtkMetaImageReader, and nibabel, run by /usr/bin/python3 (python3-vtk9, python3-nibabel).
#include "core/deform/deformationengine.h"
#include "core/deform/deformationexport.h"
#include "core/deform/deformationgrid.h"

#include "common/ioclinicalreference.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace palpate;

namespace {

// Prints one JSON object per file: dims, spacing, origin, the direction/affine where the reader gives one,
// the header text for NRRD/MHA, and every vector (x fastest).
const char *readerScript = R"PY(
import gzip, json, sys
import numpy as np
out = {}
from vtkmodules.vtkIOImage import vtkNrrdReader, vtkMetaImageReader
from vtkmodules.util.numpy_support import vtk_to_numpy
import nibabel as nib
for kind, path in (("nrrd", sys.argv[4]), ("mha", sys.argv[2])):
    r = vtkNrrdReader() if kind == "nrrd" else vtkMetaImageReader()
    r.SetFileName(path)
    r.Update()
    im = r.GetOutput()
    s = im.GetPointData().GetScalars()
    head = open(path, "rb").read(1500).split(b"\n\n")[0].decode("latin1") if kind == "nrrd" else open(path, "rb").read(1500).split(b"ElementDataFile")[0].decode("latin1")
    out[kind] = {"dims": list(im.GetDimensions()), "spacing": list(im.GetSpacing()), "origin": list(im.GetOrigin()),
                 "components": s.GetNumberOfComponents(), "values": vtk_to_numpy(s).astype(float).ravel().tolist(), "header": head}
img = nib.load(sys.argv[3])
data = np.asarray(img.dataobj)
vec = data[:, :, :, 0, :].transpose(2, 1, 0, 3).reshape(-1, 3)
out["nii"] = {"shape": list(data.shape), "intent": img.header.get_intent()[0], "affine": img.affine.ravel().tolist(),
              "values": vec.astype(float).ravel().tolist()}
# VTK 9.1's vtkNrrdReader reads only a third of gzip-encoded 3-component data, so VTK reads the raw-encoded
# copy and Python's gzip opens the gzip file's payload, which must hold the same floats.
raw = open(sys.argv[1], "rb").read()
head, payload = raw.split(b"\n\n", 1)
gz = np.frombuffer(gzip.decompress(payload), dtype="<f4").astype(float)
out["nrrd"]["gzip_header"] = head.decode("latin1")
out["nrrd"]["gzip_vs_vtk"] = float(np.abs(gz - np.array(out["nrrd"]["values"])).max()) if gz.size == len(out["nrrd"]["values"]) else 1e30
print(json.dumps(out))
)PY";

test::ReferenceRun readBack(const QString &nrrd, const QString &mha, const QString &nii, const QString &rawNrrd)
{
    return test::runPythonCode(QString::fromLatin1(readerScript), { nrrd, mha, nii, rawNrrd });
}

double maxValueDiff(const QJsonArray &values, const InverseDisplacement &f)
{
    if (values.size() != qsizetype(f.d.size() * 3))
        return 1e30;
    double worst = 0.0;
    for (std::size_t i = 0; i < f.d.size(); ++i)
        for (int c = 0; c < 3; ++c)
            worst = std::max(worst, std::abs(values[qsizetype(3 * i) + c].toDouble() - double(f.d[i][c])));
    return worst;
}

InverseDisplacement exportFor(const VolumeGeometry &g, DeformationEngine &e)
{
    e.grab(glm::dvec3(15.0, 16.0, 15.0), 7.0, glm::dvec3(3.0, 1.0, -2.0));
    e.push(glm::dvec3(8.0, 10.0, 20.0), 3.0);
    return InverseDisplacement::compute(e.field(), g, g.dims);
}

} // namespace

class TestDeformExport : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void inverseFieldIsTheInverse()
    {
        VolumeGeometry g;
        g.dims = glm::ivec3(20, 16, 12);
        g.spacing = glm::dvec3(1.5, 2.0, 2.5);
        g.origin = glm::dvec3(-10.0, 20.0, 5.0);
        const double c = std::cos(0.4), s = std::sin(0.4);
        g.direction = glm::dmat3(glm::dvec3(c, 0.0, -s), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(s, 0.0, c));
        DeformationEngine e(g, 16);
        const InverseDisplacement inv = exportFor(g, e);
        QVERIFY(inv.dims == g.dims);
        // The samples are the voxel centres and y + d(y) maps back through the forward deformation onto y.
        QVERIFY(glm::length(inv.origin - g.origin) < 1e-9);
        double worst = 0.0, largest = 0.0;
        for (int z = 0; z < inv.dims.z; ++z)
            for (int y = 0; y < inv.dims.y; ++y)
                for (int x = 0; x < inv.dims.x; ++x) {
                    const glm::dvec3 yLps = g.indexToPhysical(glm::dvec3(x, y, z));
                    const glm::vec3 d = inv.d[std::size_t(x + inv.dims.x * (y + inv.dims.y * z))];
                    const glm::dvec3 X = DeformationGrid::boxMmFromLps(g, yLps + glm::dvec3(d));
                    worst = std::max(worst, glm::length(e.field().forward(X) - DeformationGrid::boxMmFromLps(g, yLps)));
                    largest = std::max(largest, double(glm::length(d)));
                }
        qInfo("largest |d| %.3f mm, |phi(y + d(y)) - y| <= %.2e mm", largest, worst);
        QVERIFY(largest > 1.0);
        QVERIFY(worst < 1e-4);
    }

    void readBackByOtherTools_data()
    {
        QTest::addColumn<bool>("oblique");
        QTest::newRow("axis-aligned") << false;
        QTest::newRow("oblique") << true;
    }
    void readBackByOtherTools()
    {
        QFETCH(bool, oblique);
        VolumeGeometry g;
        g.dims = glm::ivec3(20, 16, 12);
        g.spacing = glm::dvec3(1.5, 2.0, 2.5);
        g.origin = glm::dvec3(-10.0, 20.0, 5.0);
        if (oblique) // a rotation about S and a flip of the j axis
            g.direction = glm::dmat3(glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(1.0, 0.0, 0.0), glm::dvec3(0.0, 0.0, 1.0));
        DeformationEngine e(g, 16);
        const InverseDisplacement inv = exportFor(g, e);
        QTemporaryDir dir;
        const QString nrrd = dir.filePath(QStringLiteral("d.nrrd")), mha = dir.filePath(QStringLiteral("d.mha")),
                      nii = dir.filePath(QStringLiteral("d.nii.gz"));
        QString err;
        const QString rawNrrd = dir.filePath(QStringLiteral("raw.nrrd"));
        for (const QString &p : { nrrd, mha, nii })
            QVERIFY2(DeformationExport::write(p, inv, &err), qPrintable(err));
        QVERIFY2(DeformationExport::write(rawNrrd, inv, &err, false), qPrintable(err));
        // VTK or nibabel not installed: a skip. Installed and failing to read the files: a failure.
        const test::ReferenceRun read = readBack(nrrd, mha, nii, rawNrrd);
        PALPATE_REQUIRE_REFERENCE(read);
        const QJsonObject r = read.json.object();

        // NIfTI (nibabel): the full affine in RAS and the LPS vectors, intent vector.
        const QJsonObject n = r.value(QStringLiteral("nii")).toObject();
        QCOMPARE(n.value(QStringLiteral("intent")).toString(), QStringLiteral("vector"));
        QCOMPARE(n.value(QStringLiteral("shape")).toArray(), QJsonArray({ 20, 16, 12, 1, 3 }));
        const QJsonArray aff = n.value(QStringLiteral("affine")).toArray();
        for (int row = 0; row < 3; ++row) {
            const double flip = row < 2 ? -1.0 : 1.0; // RAS from LPS
            for (int col = 0; col < 3; ++col)
                QVERIFY(
                    std::abs(aff[4 * row + col].toDouble() - flip * g.direction[col][row] * inv.spacing[col]) < 1e-5);
            QVERIFY(std::abs(aff[4 * row + 3].toDouble() - flip * g.origin[row]) < 1e-5);
        }
        QVERIFY(maxValueDiff(n.value(QStringLiteral("values")).toArray(), inv) < 1e-6);

        // NRRD and MHA (VTK): sizes, spacing, origin and values. VTK 9.1's readers drop the direction, so that is
        // checked in the headers they read.
        for (const char *kind : { "nrrd", "mha" }) {
            const QJsonObject o = r.value(QLatin1String(kind)).toObject();
            QCOMPARE(o.value(QStringLiteral("dims")).toArray(), QJsonArray({ 20, 16, 12 }));
            QCOMPARE(o.value(QStringLiteral("components")).toInt(), 3);
            const QJsonArray sp = o.value(QStringLiteral("spacing")).toArray(),
                             org = o.value(QStringLiteral("origin")).toArray();
            for (int a = 0; a < 3; ++a) {
                QVERIFY(std::abs(sp[a].toDouble() - inv.spacing[a]) < 1e-9);
                QVERIFY(std::abs(org[a].toDouble() - inv.origin[a]) < 1e-9);
            }
            const double diff = maxValueDiff(o.value(QStringLiteral("values")).toArray(), inv);
            qInfo("%s: values differ by at most %.2e", kind, diff);
            QVERIFY(diff < 1e-6);
            const QString head = o.value(QStringLiteral("header")).toString();
            if (QLatin1String(kind) == QLatin1String("nrrd")) {
                QCOMPARE(o.value(QStringLiteral("gzip_vs_vtk")).toDouble(), 0.0);
                const QString gzHead = o.value(QStringLiteral("gzip_header")).toString();
                QVERIFY(gzHead.contains(QLatin1String("encoding: gzip")));
                QCOMPARE(
                    gzHead.section(QLatin1String("encoding"), 0, 0), head.section(QLatin1String("encoding"), 0, 0));
                QVERIFY(head.contains(QLatin1String("space: left-posterior-superior")));
                QVERIFY(head.contains(QLatin1String("kinds: vector domain domain domain")));
                QVERIFY(head.contains(oblique ? QLatin1String("space directions: none (0,1.5,0) (2,0,0) (0,0,2.5)")
                                              : QLatin1String("space directions: none (1.5,0,0) (0,2,0) (0,0,2.5)")));
            } else {
                QVERIFY(head.contains(oblique ? QLatin1String("TransformMatrix = 0 1 0 1 0 0 0 0 1")
                                              : QLatin1String("TransformMatrix = 1 0 0 0 1 0 0 0 1")));
            }
        }
    }

    void refusesUnknownExtension()
    {
        InverseDisplacement f;
        f.dims = glm::ivec3(2);
        f.d.assign(8, glm::vec3(0.0f));
        QString err;
        QVERIFY(!DeformationExport::write(QStringLiteral("/tmp/x.tiff"), f, &err));
        QVERIFY(err.contains(QLatin1String(".nrrd")));
    }
};

QTEST_GUILESS_MAIN(TestDeformExport)
#include "tst_deformexport.moc"
