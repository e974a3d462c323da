// SPDX-License-Identifier: MIT
#include "core/io/volumewriter.h"

#include "core/io/geometryfrommatrix.h"

#include <nifti2_io.h>

#include <QFile>

#include <cstring>
#include <memory>

namespace palpate {

namespace {

int niftiType(VoxelType t)
{
    switch (t) {
    case VoxelType::UInt8:
        return NIFTI_TYPE_UINT8;
    case VoxelType::Int8:
        return NIFTI_TYPE_INT8;
    case VoxelType::UInt16:
        return NIFTI_TYPE_UINT16;
    case VoxelType::Int16:
        return NIFTI_TYPE_INT16;
    case VoxelType::UInt32:
        return NIFTI_TYPE_UINT32;
    case VoxelType::Int32:
        return NIFTI_TYPE_INT32;
    case VoxelType::Float32:
        break;
    }
    return NIFTI_TYPE_FLOAT32;
}

} // namespace

bool writeNiftiFile(const Volume &v, const QString &path, QString *error)
{
    static const bool quiet = [] {
        nifti_set_debug_level(0); // nifticlib's own stderr messages; we report failures ourselves
        return true;
    }();
    (void)quiet;
    const glm::ivec3 d = v.dims();
    const bool big = d.x > 32767 || d.y > 32767 || d.z > 32767; // NIfTI-1 stores dims as int16
    const int64_t dims[8] = { 3, d.x, d.y, d.z, 1, 1, 1, 1 };
    // Header only (data_fill 0): the voxels are borrowed below and detached again before freeing.
    std::unique_ptr<nifti_image, decltype(&nifti_image_free)> nim(
        nifti_make_new_nim(dims, niftiType(v.voxelType()), 0), &nifti_image_free);
    if (!nim) {
        *error = QStringLiteral("nifticlib could not create a header");
        return false;
    }
    const VolumeGeometry &g = v.geometry();
    const glm::dmat4 ras = rasAffine(g);
    nifti_dmat44 m {};
    for (int r = 0; r < 4; ++r)
        for (int c = 0; c < 4; ++c)
            m.m[r][c] = ras[c][r];
    nim->sform_code = NIFTI_XFORM_SCANNER_ANAT;
    nim->qform_code = NIFTI_XFORM_SCANNER_ANAT;
    nim->sto_xyz = m;
    nim->sto_ijk = nifti_dmat44_inverse(m);
    // The quaternion holds rotation and pixdim only; a sheared direction is exact in the sform alone.
    double qb, qc, qd, qx, qy, qz, dx, dy, dz, qfac;
    nifti_dmat44_to_quatern(m, &qb, &qc, &qd, &qx, &qy, &qz, &dx, &dy, &dz, &qfac);
    nim->quatern_b = qb;
    nim->quatern_c = qc;
    nim->quatern_d = qd;
    nim->qoffset_x = qx;
    nim->qoffset_y = qy;
    nim->qoffset_z = qz;
    nim->qfac = qfac;
    nim->qto_xyz = nifti_quatern_to_dmat44(qb, qc, qd, qx, qy, qz, g.spacing.x, g.spacing.y, g.spacing.z, qfac);
    nim->qto_ijk = nifti_dmat44_inverse(nim->qto_xyz);
    nim->dx = nim->pixdim[1] = g.spacing.x;
    nim->dy = nim->pixdim[2] = g.spacing.y;
    nim->dz = nim->pixdim[3] = g.spacing.z;
    nim->xyz_units = NIFTI_UNITS_MM;
    nim->scl_slope = 1.0; // voxels are already in data units
    nim->scl_inter = 0.0;
    const QString desc = v.metadata.value(QStringLiteral("Description"), QStringLiteral("written by Palpate")).left(79);
    std::strncpy(nim->descrip, desc.toLatin1().constData(), sizeof nim->descrip - 1);
    nim->nifti_type = big ? NIFTI_FTYPE_NIFTI2_1 : NIFTI_FTYPE_NIFTI1_1;
    const QByteArray name = QFile::encodeName(path);
    if (nifti_set_filenames(nim.get(), name.constData(), 0, 1) != 0) {
        *error = QStringLiteral("nifticlib rejected the file name");
        return false;
    }
    nim->data = const_cast<void *>(v.data()); // read only while writing
    znzFile fp = nifti_image_write_hdr_img(nim.get(), 1, "wb"); // write_data 1: writes everything and closes
    nim->data = nullptr;
    if (fp)
        znzclose(fp);
    // nifticlib reports write errors only on stderr: read the header back and check the length instead.
    std::unique_ptr<nifti_image, decltype(&nifti_image_free)> back(
        nifti_image_read(name.constData(), 0), &nifti_image_free);
    if (!back || back->nx != d.x || back->ny != d.y || back->nz != d.z) {
        *error = QStringLiteral("nifticlib could not write %1").arg(path);
        return false;
    }
    if (!nifti_is_gzfile(name.constData())
        && nifti_get_filesize(name.constData()) < back->iname_offset + v.byteSize()) {
        *error = QStringLiteral("nifticlib wrote a short file (disk full?)");
        return false;
    }
    return true;
}

} // namespace palpate
