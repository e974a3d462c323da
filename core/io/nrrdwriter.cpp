// SPDX-License-Identifier: MIT
#include "core/io/volumewriter.h"

#include <teem/nrrd.h>

#include <QFile>

#include <memory>

namespace palpate {

namespace {

int teemType(VoxelType t)
{
    switch (t) {
    case VoxelType::UInt8:
        return nrrdTypeUChar;
    case VoxelType::Int8:
        return nrrdTypeChar;
    case VoxelType::UInt16:
        return nrrdTypeUShort;
    case VoxelType::Int16:
        return nrrdTypeShort;
    case VoxelType::UInt32:
        return nrrdTypeUInt;
    case VoxelType::Int32:
        return nrrdTypeInt;
    case VoxelType::Float32:
        break;
    }
    return nrrdTypeFloat;
}

QString teemError()
{
    char *err = biffGetDone(NRRD);
    const QString s = err ? QString::fromLocal8Bit(err).trimmed() : QStringLiteral("unknown teem error");
    free(err);
    return s;
}

// NRRD keys may not contain ":=" or newlines; values may not contain newlines.
QByteArray cleanKey(const QString &k)
{
    return k.simplified().replace(QLatin1String(":="), QLatin1String("_")).toUtf8();
}

} // namespace

bool writeNrrdFile(const Volume &v, const QString &path, QString *error)
{
    static const bool quiet = [] {
        nrrdStateVerboseIO = 0;
        return true;
    }();
    (void)quiet;
    // nrrdNix frees the struct but not the (borrowed) voxels.
    std::unique_ptr<Nrrd, decltype(&nrrdNix)> n(nrrdNew(), &nrrdNix);
    std::unique_ptr<NrrdIoState, decltype(&nrrdIoStateNix)> nio(nrrdIoStateNew(), &nrrdIoStateNix);
    const glm::ivec3 d = v.dims();
    size_t sizes[3] = { size_t(d.x), size_t(d.y), size_t(d.z) };
    // teem takes a non-const pointer for reading and writing alike; writing does not modify the voxels.
    if (nrrdWrap_nva(n.get(), const_cast<void *>(v.data()), teemType(v.voxelType()), 3, sizes)) {
        *error = teemError();
        return false;
    }
    nrrdSpaceSet(n.get(), nrrdSpaceLeftPosteriorSuperior);
    const VolumeGeometry &g = v.geometry();
    for (int a = 0; a < 3; ++a) {
        n->spaceOrigin[a] = g.origin[a];
        for (int c = 0; c < 3; ++c)
            n->axis[a].spaceDirection[c] = g.direction[a][c] * g.spacing[a];
        n->axis[a].kind = nrrdKindDomain;
        n->axis[a].center = nrrdCenterCell;
    }
    for (auto it = v.metadata.cbegin(); it != v.metadata.cend(); ++it) {
        const QByteArray key = cleanKey(it.key());
        const QByteArray value = it.value().simplified().toUtf8();
        if (!key.isEmpty())
            nrrdKeyValueAdd(n.get(), key.constData(), value.constData());
    }
    nio->encoding = nrrdEncodingGzip;
    nio->zlibLevel = 6;
    const QByteArray name = QFile::encodeName(path);
    if (nrrdSave(name.constData(), n.get(), nio.get())) {
        *error = QStringLiteral("teem could not write NRRD: %1").arg(teemError());
        return false;
    }
    return true;
}

} // namespace palpate
