// SPDX-License-Identifier: MIT
#include "core/deform/deformationstatefile.h"

#include "core/deform/deformationengine.h"
#include "core/deform/deformationgrid.h"
#include "core/deform/teemio.h"
#include "core/io/nrrdreader.h"

#include <QFileInfo>
#include <QStringList>

#include <teem/nrrd.h>
#include <zlib.h>

#include <cmath>
#include <memory>

namespace palpate {

namespace {

QString num(double v)
{
    return QString::number(v, 'g', 17);
}

QString nums(std::initializer_list<double> vs)
{
    QStringList out;
    for (double v : vs)
        out << num(v);
    return out.join(QLatin1Char(' '));
}

std::uint32_t fieldCrc(const std::vector<glm::vec3> &u)
{
    uLong crc = crc32(0L, Z_NULL, 0);
    const auto *bytes = reinterpret_cast<const Bytef *>(u.data());
    std::size_t left = u.size() * sizeof(glm::vec3);
    while (left > 0) { // crc32 takes a uInt length
        const uInt chunk = uInt(std::min<std::size_t>(left, 1u << 30));
        crc = crc32(crc, bytes, chunk);
        bytes += chunk;
        left -= chunk;
    }
    return std::uint32_t(crc);
}

struct NrrdDeleter
{
    void operator()(Nrrd *n) const { nrrdNuke(n); }
};

bool addKey(Nrrd *n, const char *key, const QString &value)
{
    return nrrdKeyValueAdd(n, key, value.toUtf8().constData()) == 0;
}

// Reads `count` finite doubles from key `key`.
bool readNumbers(const Nrrd *n, const char *key, int count, double *out, QString *why)
{
    char *raw = nrrdKeyValueGet(n, key);
    if (!raw) {
        *why = QStringLiteral("the field %1 is missing").arg(QLatin1String(key));
        return false;
    }
    const QString text = QString::fromUtf8(raw);
    std::free(raw);
    const QStringList parts = text.split(QLatin1Char(' '), Qt::SkipEmptyParts);
    if (parts.size() != count) {
        *why = QStringLiteral("the field %1 should hold %2 numbers").arg(QLatin1String(key)).arg(count);
        return false;
    }
    for (int i = 0; i < count; ++i) {
        bool ok = false;
        out[i] = parts[i].toDouble(&ok);
        if (!ok || !std::isfinite(out[i])) {
            *why = QStringLiteral("the field %1 holds a bad number '%2'").arg(QLatin1String(key), parts[i]);
            return false;
        }
    }
    return true;
}

// "chainmail_limits_<class>": compression stretch shear of each tissue class.
QByteArray classKey(TissueClass c)
{
    return QByteArray("chainmail_limits_") + tissueClassName(c);
}

bool addClassKeys(Nrrd *n, const ChainMailParams &p)
{
    for (int c = 0; c < tissueClassCount; ++c) {
        const LinkLimits &l = p.tissue[std::size_t(c)];
        if (!addKey(n, classKey(TissueClass(c)).constData(), nums({ l.compression, l.stretch, l.shear })))
            return false;
    }
    return true;
}

// Files written before tissue classes have none of these keys (the caller's uniform limits stay); a file with
// some of them must have all.
bool readClassKeys(const Nrrd *n, ChainMailParams *p, QString *why)
{
    int found = 0;
    for (int c = 0; c < tissueClassCount; ++c) {
        char *raw = nrrdKeyValueGet(n, classKey(TissueClass(c)).constData());
        found += raw ? 1 : 0;
        std::free(raw);
    }
    if (found == 0)
        return true;
    for (int c = 0; c < tissueClassCount; ++c) {
        double v[3];
        if (!readNumbers(n, classKey(TissueClass(c)).constData(), 3, v, why))
            return false;
        p->tissue[std::size_t(c)] = LinkLimits { v[0], v[1], v[2] };
    }
    return true;
}

} // namespace

bool DeformationStateFile::save(const QString &path, const DeformationState &state, QString *error)
{
    const VolumeGeometry &g = state.volume;
    const DisplacementField &f = state.field;
    if (f.isEmpty() || !g.isValid()) {
        *error = QStringLiteral("%1: nothing to save (no volume or no deformation grid)").arg(path);
        return false;
    }
    std::unique_ptr<Nrrd, NrrdDeleter> n(nrrdNew());
    // nrrdWrap does not copy: the field's own buffer is written, so saving costs no extra copy.
    void *data = const_cast<glm::vec3 *>(f.values().data());
    const glm::ivec3 nodes = f.nodes();
    if (nrrdWrap_va(n.get(), data, nrrdTypeFloat, 4u, std::size_t(3), std::size_t(nodes.x), std::size_t(nodes.y),
            std::size_t(nodes.z))
        != 0) {
        *error = QStringLiteral("%1: %2").arg(path, teemio::takeError());
        return false;
    }
    nrrdSpaceSet(n.get(), nrrdSpaceLeftPosteriorSuperior);
    const glm::dvec3 origin = DeformationGrid::lpsFromBoxMm(g, glm::dvec3(0.0));
    nrrdSpaceOriginSet(n.get(), &origin.x);
    const glm::dvec3 h = f.nodeSpacingMm();
    for (int a = 0; a < 3; ++a) {
        n->axis[0].spaceDirection[a] = AIR_NAN;
        for (int c = 0; c < 3; ++c)
            n->axis[a + 1].spaceDirection[c] = g.direction[a][c] * h[a];
        n->axis[a + 1].kind = nrrdKindDomain;
        for (int c = 0; c < 3; ++c)
            n->measurementFrame[a][c] = g.direction[a][c];
    }
    n->axis[0].kind = nrrdKindVector;
    const ChainMailParams &p = state.params;
    const glm::dmat3 &d = g.direction;
    const bool ok = addKey(n.get(), formatKey, QString::number(formatVersion))
        && addKey(n.get(), "volume_dims", QStringLiteral("%1 %2 %3").arg(g.dims.x).arg(g.dims.y).arg(g.dims.z))
        && addKey(n.get(), "volume_spacing", nums({ g.spacing.x, g.spacing.y, g.spacing.z }))
        && addKey(n.get(), "volume_origin", nums({ g.origin.x, g.origin.y, g.origin.z }))
        && addKey(n.get(), "volume_direction",
            nums({ d[0][0], d[0][1], d[0][2], d[1][0], d[1][1], d[1][2], d[2][0], d[2][1], d[2][2] }))
        && addKey(n.get(), "displacement", QStringLiteral("forward u(X), phi(X) = X + u(X), mm along the volume axes"))
        && addKey(n.get(), "chainmail_compression", num(p.limits(TissueClass::Soft).compression))
        && addKey(n.get(), "chainmail_stretch", num(p.limits(TissueClass::Soft).stretch))
        && addKey(n.get(), "chainmail_shear", num(p.limits(TissueClass::Soft).shear)) && addClassKeys(n.get(), p)
        && addKey(n.get(), "chainmail_settle_iterations", QString::number(p.settleIterations))
        && addKey(n.get(), "chainmail_relax_iterations", QString::number(p.relaxIterations))
        && addKey(n.get(), "chainmail_pin_border", QString::number(p.pinBorder ? 1 : 0))
        && addKey(n.get(), "stroke_count", QString::number(state.strokes.size()))
        && addKey(n.get(), "stroke_log", state.strokes.toText())
        && addKey(n.get(), "field_crc32", QString::number(fieldCrc(f.values())));
    if (!ok) {
        *error = QStringLiteral("%1: %2").arg(path, teemio::takeError());
        return false;
    }
    QByteArray bytes;
    QString why;
    if (!teemio::writeNrrd(n.get(), true, &bytes, &why)) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    n->data = nullptr; // not ours to free
    return teemio::saveAtomically(path, bytes, error);
}

std::optional<DeformationState> DeformationStateFile::load(const QString &path, QString *error)
{
    auto fail = [&](const QString &why) -> std::optional<DeformationState> {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return std::nullopt;
    };
    if (!QFileInfo(path).isFile())
        return fail(QStringLiteral("no such file"));
    // The header alone first: teem allocates what "sizes" says before reading, so a hostile header must be
    // refused before the data is loaded.
    if (!hasNrrdMagicLine(path))
        return fail(QStringLiteral("not a NRRD file (the first line must be NRRD0001 to NRRD0005)"));
    std::unique_ptr<Nrrd, NrrdDeleter> n(nrrdNew());
    {
        NrrdIoState *nio = nrrdIoStateNew();
        nrrdIoStateSet(nio, nrrdIoStateSkipData, AIR_TRUE);
        const int rc = nrrdLoad(n.get(), QFile::encodeName(path).constData(), nio);
        const bool detached = nio->dataFNArr && nio->dataFNArr->len > 0;
        nrrdIoStateNix(nio);
        if (rc != 0)
            return fail(QStringLiteral("not a readable NRRD file: %1").arg(teemio::takeError()));
        // Palpate writes the data attached; a "data file:" line could name a device or a pipe that never ends.
        if (detached)
            return fail(QStringLiteral("a detached header: a deformation state holds its data in the same file"));
        if (n->dim != 4 || n->type != nrrdTypeFloat || n->axis[0].size != 3)
            return fail(QStringLiteral("expected 3-component float vectors on a 3D grid"));
        for (int a = 1; a < 4; ++a)
            if (n->axis[a].size < std::size_t(DeformationGrid::minNodes)
                || n->axis[a].size > std::size_t(DeformationGrid::maxNodes))
                return fail(QStringLiteral("the grid %1x%2x%3 is outside %4..%5 nodes per axis")
                                .arg(n->axis[1].size)
                                .arg(n->axis[2].size)
                                .arg(n->axis[3].size)
                                .arg(DeformationGrid::minNodes)
                                .arg(DeformationGrid::maxNodes));
    }
    n.reset(nrrdNew());
    if (nrrdLoad(n.get(), QFile::encodeName(path).constData(), nullptr) != 0)
        return fail(QStringLiteral("not a readable NRRD file: %1").arg(teemio::takeError()));
    char *version = nrrdKeyValueGet(n.get(), formatKey);
    const QString v = version ? QString::fromUtf8(version) : QString();
    std::free(version);
    if (v.isEmpty())
        return fail(QStringLiteral("not a Palpate deformation state (no %1 field)").arg(QLatin1String(formatKey)));
    if (v.toInt() != formatVersion)
        return fail(
            QStringLiteral("deformation state version %1 is not supported (expected %2)").arg(v).arg(formatVersion));
    if (n->dim != 4 || n->type != nrrdTypeFloat || n->axis[0].size != 3)
        return fail(QStringLiteral("expected 3-component float vectors on a 3D grid"));
    const glm::ivec3 nodes(int(n->axis[1].size), int(n->axis[2].size), int(n->axis[3].size));
    if (DeformationGrid::clampNodeCounts(nodes) != nodes)
        return fail(QStringLiteral("the grid %1x%2x%3 is outside 4..128 nodes per axis")
                        .arg(nodes.x)
                        .arg(nodes.y)
                        .arg(nodes.z));

    DeformationState s;
    QString why;
    double dims[3], spacing[3], origin[3], dir[9], comp, stretch, shear, relax, pin, count, crc;
    if (!readNumbers(n.get(), "volume_dims", 3, dims, &why) || !readNumbers(n.get(), "volume_spacing", 3, spacing, &why)
        || !readNumbers(n.get(), "volume_origin", 3, origin, &why)
        || !readNumbers(n.get(), "volume_direction", 9, dir, &why)
        || !readNumbers(n.get(), "chainmail_compression", 1, &comp, &why)
        || !readNumbers(n.get(), "chainmail_stretch", 1, &stretch, &why)
        || !readNumbers(n.get(), "chainmail_shear", 1, &shear, &why)
        || !readNumbers(n.get(), "chainmail_relax_iterations", 1, &relax, &why)
        || !readNumbers(n.get(), "chainmail_pin_border", 1, &pin, &why)
        || !readNumbers(n.get(), "stroke_count", 1, &count, &why)
        || !readNumbers(n.get(), "field_crc32", 1, &crc, &why))
        return fail(why);
    for (int a = 0; a < 3; ++a) {
        if (dims[a] < 1 || dims[a] > 1e6 || dims[a] != std::floor(dims[a]))
            return fail(QStringLiteral("bad volume_dims"));
        s.volume.dims[a] = int(dims[a]);
        s.volume.spacing[a] = spacing[a];
        s.volume.origin[a] = origin[a];
        for (int b = 0; b < 3; ++b)
            s.volume.direction[a][b] = dir[3 * a + b];
    }
    if (!s.volume.isValid())
        return fail(QStringLiteral("the recorded volume grid is not valid"));
    // Files from before tissue classes hold one set of limits: every class gets them, as they were used.
    s.params = ChainMailParams::uniform(comp, stretch, shear);
    if (!readClassKeys(n.get(), &s.params, &why))
        return fail(why);
    // Range before the cast: a double beyond int's range does not convert (undefined behaviour).
    if (!(relax >= 0.0 && relax <= 1e6) || !(count >= 0.0 && count <= 1e9) || !(crc >= 0.0 && crc <= 4294967295.0))
        return fail(QStringLiteral("the ChainMail parameters or the stroke count are out of range"));
    s.params.relaxIterations = int(relax);
    s.params.pinBorder = pin != 0.0;
    s.params.settleIterations = 0;
    if (char *settle = nrrdKeyValueGet(n.get(), "chainmail_settle_iterations")) {
        bool ok = false;
        const int v = QString::fromUtf8(settle).trimmed().toInt(&ok);
        std::free(settle);
        if (!ok || v < 0 || v > 1000)
            return fail(QStringLiteral("the ChainMail parameters are out of range"));
        s.params.settleIterations = v;
    }
    if (!s.params.isValid() || relax != std::floor(relax))
        return fail(QStringLiteral("the ChainMail parameters are out of range"));
    char *log = nrrdKeyValueGet(n.get(), "stroke_log");
    const QString logText = log ? QString::fromUtf8(log) : QString();
    std::free(log);
    std::optional<StrokeLog> strokes = StrokeLog::fromText(logText);
    if (!strokes || strokes->size() != int(count))
        return fail(QStringLiteral("the stroke log is damaged"));
    s.strokes = *strokes;

    s.field = DisplacementField(nodes, s.volume.boxSizeMm());
    std::vector<glm::vec3> &u = s.field.mutableValues();
    if (nrrdElementNumber(n.get()) != u.size() * 3)
        return fail(
            QStringLiteral("the data holds %1 values, expected %2").arg(nrrdElementNumber(n.get())).arg(u.size() * 3));
    std::memcpy(u.data(), n->data, u.size() * sizeof(glm::vec3));
    if (fieldCrc(u) != std::uint32_t(crc))
        return fail(QStringLiteral("the displacement data is corrupt (checksum mismatch)"));
    for (const glm::vec3 &x : u)
        if (!std::isfinite(x.x) || !std::isfinite(x.y) || !std::isfinite(x.z))
            return fail(QStringLiteral("the displacement data holds non-finite values"));
    s.field.touch();
    return s;
}

bool DeformationStateFile::loadInto(DeformationEngine &engine, const QString &path, QString *error)
{
    std::optional<DeformationState> s = load(path, error);
    if (!s)
        return false;
    QString why;
    if (!engine.setState(std::move(*s), &why)) {
        *error = QStringLiteral("%1: %2").arg(path, why);
        return false;
    }
    return true;
}

} // namespace palpate
