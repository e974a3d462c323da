// SPDX-License-Identifier: MIT
#include "core/deform/deformationexport.h"

#include "core/deform/teemio.h"

#include <QFile>
#include <QTemporaryDir>

// nifti2_io, not nifti1_io: palpate_nifti links libnifti2 first, which exports the same nifti_* names for its
// 64-bit nifti_image, so the nifti1 header would describe the wrong struct.
#include <nifti2_io.h>
#include <zlib.h>

#include <cstring>
#include <memory>

namespace palpate {

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 17);
}

struct NrrdDeleter
{
    void operator()(Nrrd *n) const { nrrdNix(n); } // the data is the caller's
};

bool checkField(const QString &path, const InverseDisplacement &f, QString *error)
{
    if (f.sampleCount() <= 0 || f.d.size() != std::size_t(f.sampleCount())) {
        *error = QStringLiteral("%1: the displacement grid is empty or inconsistent").arg(path);
        return false;
    }
    return true;
}

} // namespace

std::optional<DeformationExport::Format> DeformationExport::formatForPath(const QString &path)
{
    const QString p = path.toLower();
    if (p.endsWith(QLatin1String(".nrrd")))
        return Format::Nrrd;
    if (p.endsWith(QLatin1String(".mha")))
        return Format::MetaImage;
    if (p.endsWith(QLatin1String(".nii.gz")) || p.endsWith(QLatin1String(".nii")))
        return Format::Nifti;
    return std::nullopt;
}

bool DeformationExport::write(const QString &path, const InverseDisplacement &field, QString *error, bool compress)
{
    const std::optional<Format> f = formatForPath(path);
    if (!f) {
        *error = QStringLiteral("%1: unknown extension (use .nrrd, .mha or .nii.gz)").arg(path);
        return false;
    }
    return write(path, field, *f, error, compress);
}

bool DeformationExport::write(
    const QString &path, const InverseDisplacement &field, Format format, QString *error, bool compress)
{
    if (!checkField(path, field, error))
        return false;
    switch (format) {
    case Format::Nrrd:
        return writeNrrd(path, field, compress, error);
    case Format::MetaImage:
        return writeMetaImage(path, field, compress, error);
    case Format::Nifti:
        return writeNifti(path, field, error);
    }
    return false;
}

bool DeformationExport::writeNrrd(const QString &path, const InverseDisplacement &f, bool compress, QString *error)
{
    std::unique_ptr<Nrrd, NrrdDeleter> n(nrrdNew());
    void *data = const_cast<glm::vec3 *>(f.d.data());
    if (nrrdWrap_va(n.get(), data, nrrdTypeFloat, 4u, std::size_t(3), std::size_t(f.dims.x), std::size_t(f.dims.y),
            std::size_t(f.dims.z))
        != 0) {
        *error = QStringLiteral("%1: %2").arg(path, teemio::takeError());
        return false;
    }
    nrrdSpaceSet(n.get(), nrrdSpaceLeftPosteriorSuperior);
    nrrdSpaceOriginSet(n.get(), &f.origin.x);
    n->axis[0].kind = nrrdKindVector;
    for (int a = 0; a < 3; ++a) {
        n->axis[0].spaceDirection[a] = AIR_NAN;
        for (int c = 0; c < 3; ++c)
            n->axis[a + 1].spaceDirection[c] = f.direction[a][c] * f.spacing[a];
        n->axis[a + 1].kind = nrrdKindDomain;
    }
    if (nrrdKeyValueAdd(n.get(), "displacement", "inverse d(y) = phi^-1(y) - y, LPS mm, ITK resampling convention") != 0
        || nrrdKeyValueAdd(n.get(), "displacement_direction", "fixed_to_moving") != 0) {
        *error = QStringLiteral("%1: %2").arg(path, teemio::takeError());
        return false;
    }
    QByteArray bytes;
    QString why;
    if (!teemio::writeNrrd(n.get(), compress, &bytes, &why)) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    return teemio::saveAtomically(path, bytes, error);
}

bool DeformationExport::writeMetaImage(const QString &path, const InverseDisplacement &f, bool compress, QString *error)
{
    const auto *raw = reinterpret_cast<const Bytef *>(f.d.data());
    const uLong rawSize = uLong(f.d.size() * sizeof(glm::vec3));
    QByteArray packed;
    if (compress) {
        packed.resize(qsizetype(compressBound(rawSize)));
        uLongf packedSize = uLongf(packed.size());
        if (compress2(reinterpret_cast<Bytef *>(packed.data()), &packedSize, raw, rawSize, 6) != Z_OK) {
            *error = QStringLiteral("%1: zlib could not compress the data").arg(path);
            return false;
        }
        packed.resize(qsizetype(packedSize));
    } else {
        packed = QByteArray(reinterpret_cast<const char *>(raw), qsizetype(rawSize));
    }
    const glm::dmat3 &d = f.direction;
    // MetaIO writes TransformMatrix one axis direction after another (ITK's direction matrix transposed);
    // ElementDataFile must come last, the data follows its line.
    QString header;
    header += QStringLiteral("ObjectType = Image\nNDims = 3\nBinaryData = True\nBinaryDataByteOrderMSB = False\n");
    header += compress ? QStringLiteral("CompressedData = True\nCompressedDataSize = %1\n").arg(packed.size())
                       : QStringLiteral("CompressedData = False\n");
    header += QStringLiteral("TransformMatrix = %1 %2 %3 %4 %5 %6 %7 %8 %9\n")
                  .arg(num(d[0][0]), num(d[0][1]), num(d[0][2]), num(d[1][0]), num(d[1][1]), num(d[1][2]), num(d[2][0]),
                      num(d[2][1]), num(d[2][2]));
    header += QStringLiteral("Offset = %1 %2 %3\n").arg(num(f.origin.x), num(f.origin.y), num(f.origin.z));
    header += QStringLiteral("CenterOfRotation = 0 0 0\nAnatomicalOrientation = RAI\n");
    header += QStringLiteral("ElementSpacing = %1 %2 %3\n").arg(num(f.spacing.x), num(f.spacing.y), num(f.spacing.z));
    header += QStringLiteral("DimSize = %1 %2 %3\n").arg(f.dims.x).arg(f.dims.y).arg(f.dims.z);
    header += QStringLiteral("ElementNumberOfChannels = 3\nElementType = MET_FLOAT\nElementDataFile = LOCAL\n");
    return teemio::saveAtomically(path, header.toLatin1() + packed, error);
}

bool DeformationExport::writeNifti(const QString &path, const InverseDisplacement &f, QString *error)
{
    const std::int64_t dim[8] = { 5, f.dims.x, f.dims.y, f.dims.z, 1, 3, 1, 1 };
    std::unique_ptr<nifti_image, void (*)(nifti_image *)> nim(
        nifti_make_new_nim(dim, NIFTI_TYPE_FLOAT32, 1), nifti_image_free);
    if (!nim) {
        *error = QStringLiteral("%1: nifticlib could not make the image").arg(path);
        return false;
    }
    // NIfTI keeps vector components in separate volumes (dim 5 is slower than x, y, z).
    auto *out = static_cast<float *>(nim->data);
    const std::size_t count = f.d.size();
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < 3; ++c)
            out[std::size_t(c) * count + i] = f.d[i][c];
    nim->intent_code = NIFTI_INTENT_VECTOR;
    std::strncpy(nim->intent_name, "LPS vectors", sizeof(nim->intent_name) - 1);
    std::strncpy(nim->descrip, "Palpate inverse displacement d(y)=phi^-1(y)-y, LPS mm", sizeof(nim->descrip) - 1);
    nim->xyz_units = NIFTI_UNITS_MM;
    nim->pixdim[1] = nim->dx = f.spacing.x;
    nim->pixdim[2] = nim->dy = f.spacing.y;
    nim->pixdim[3] = nim->dz = f.spacing.z;
    // Grid geometry in RAS: negate the L and P rows of the LPS affine.
    nifti_dmat44 m {};
    for (int r = 0; r < 3; ++r) {
        const double flip = r < 2 ? -1.0 : 1.0;
        for (int c = 0; c < 3; ++c)
            m.m[r][c] = flip * f.direction[c][r] * f.spacing[c];
        m.m[r][3] = flip * f.origin[r];
    }
    m.m[3][3] = 1.0;
    nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    nim->sto_xyz = m;
    nim->sto_ijk = nifti_dmat44_inverse(m);
    nim->qform_code = NIFTI_XFORM_SCANNER_ANAT;
    nifti_dmat44_to_quatern(m, &nim->quatern_b, &nim->quatern_c, &nim->quatern_d, &nim->qoffset_x, &nim->qoffset_y,
        &nim->qoffset_z, nullptr, nullptr, nullptr, &nim->qfac);
    nim->qto_xyz = nifti_quatern_to_dmat44(nim->quatern_b, nim->quatern_c, nim->quatern_d, nim->qoffset_x,
        nim->qoffset_y, nim->qoffset_z, nim->dx, nim->dy, nim->dz, nim->qfac);
    nim->qto_ijk = nifti_dmat44_inverse(nim->qto_xyz);
    nim->pixdim[0] = nim->qfac;

    // nifticlib writes only to a named file: write into a private temporary folder, then commit the bytes.
    QTemporaryDir tmp;
    if (!tmp.isValid()) {
        *error = QStringLiteral("%1: cannot make a temporary folder").arg(path);
        return false;
    }
    const bool gz = path.toLower().endsWith(QLatin1String(".gz"));
    const QString tmpPath = tmp.filePath(gz ? QStringLiteral("export.nii.gz") : QStringLiteral("export.nii"));
    if (nifti_set_filenames(nim.get(), QFile::encodeName(tmpPath).constData(), 0, 1) != 0) {
        *error = QStringLiteral("%1: nifticlib refused the file name").arg(path);
        return false;
    }
    nim->nifti_type = NIFTI_FTYPE_NIFTI1_1; // NIfTI-1: what ITK 5.2, ANTs and nibabel all read
    nifti_image_write(nim.get());
    QFile written(tmpPath);
    if (!written.open(QIODevice::ReadOnly) || written.size() < 352) {
        *error = QStringLiteral("%1: nifticlib did not write the file").arg(path);
        return false;
    }
    return teemio::saveAtomically(path, written.readAll(), error);
}

} // namespace palpate
