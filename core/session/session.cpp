// SPDX-License-Identifier: MIT
#include "core/session/session.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <cmath>
#include <limits>
#include <type_traits>

namespace palpate {

namespace {

constexpr const char *kFormat = "palpate-session";

QJsonArray vec(const glm::dvec3 &v)
{
    return QJsonArray { v.x, v.y, v.z };
}

// A float field holds what a float can: a larger double would become infinity, which JSON cannot store, so the
// session would load but not save (found by fuzz/fuzz_session.cpp).
template<typename T> bool fitsValueType(double d)
{
    if constexpr (std::is_same_v<T, float>)
        return std::abs(d) <= double(std::numeric_limits<float>::max());
    else
        return true;
}

// Reads one session; the first problem wins and names the field, so a malformed file says where it is wrong.
class Reader
{
public:
    QString error;

    bool fail(const QString &what)
    {
        if (error.isEmpty())
            error = what;
        return false;
    }
    bool number(const QJsonObject &o, const char *key, double *out, const QString &where)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return true; // keep the default
        if (!v.isDouble() || !std::isfinite(v.toDouble()))
            return fail(QStringLiteral("%1.%2 must be a number").arg(where, QLatin1String(key)));
        *out = v.toDouble();
        return true;
    }
    bool integer(const QJsonObject &o, const char *key, int *out, const QString &where)
    {
        double d = *out;
        if (!number(o, key, &d, where))
            return false;
        if (d != std::floor(d) || std::abs(d) > 1e9)
            return fail(QStringLiteral("%1.%2 must be an integer").arg(where, QLatin1String(key)));
        *out = int(d);
        return true;
    }
    bool boolean(const QJsonObject &o, const char *key, bool *out, const QString &where)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        if (!v.isBool())
            return fail(QStringLiteral("%1.%2 must be true or false").arg(where, QLatin1String(key)));
        *out = v.toBool();
        return true;
    }
    template<typename V> bool vector(const QJsonValue &v, V *out, const QString &where)
    {
        constexpr int n = V::length();
        const QJsonArray a = v.toArray();
        if (!v.isArray() || a.size() != n)
            return fail(QStringLiteral("%1 must be an array of %2 numbers").arg(where).arg(n));
        for (int i = 0; i < n; ++i) {
            if (!a[i].isDouble() || !std::isfinite(a[i].toDouble())
                || !fitsValueType<typename V::value_type>(a[i].toDouble()))
                return fail(QStringLiteral("%1 must be an array of %2 numbers").arg(where).arg(n));
            (*out)[i] = typename V::value_type(a[i].toDouble());
        }
        return true;
    }
    template<typename V> bool vector(const QJsonObject &o, const char *key, V *out, const QString &where)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        return v.isUndefined() || vector(v, out, where + QLatin1Char('.') + QLatin1String(key));
    }
    bool object(const QJsonObject &o, const char *key, QJsonObject *out, const QString &where, bool required = false)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return required ? fail(QStringLiteral("%1.%2 is missing").arg(where, QLatin1String(key))) : true;
        if (!v.isObject())
            return fail(QStringLiteral("%1.%2 must be an object").arg(where, QLatin1String(key)));
        *out = v.toObject();
        return true;
    }
    bool string(const QJsonObject &o, const char *key, QString *out, const QString &where)
    {
        const QJsonValue v = o.value(QLatin1String(key));
        if (v.isUndefined())
            return true;
        if (!v.isString())
            return fail(QStringLiteral("%1.%2 must be a string").arg(where, QLatin1String(key)));
        *out = v.toString();
        return true;
    }
    bool base64(const QJsonObject &o, const char *key, QByteArray *out, const QString &where)
    {
        QString s;
        if (!string(o, key, &s, where))
            return false;
        const auto r = QByteArray::fromBase64Encoding(s.toLatin1(), QByteArray::AbortOnBase64DecodingErrors);
        if (!r)
            return fail(QStringLiteral("%1.%2 is not base64").arg(where, QLatin1String(key)));
        *out = *r;
        return true;
    }
};

QJsonObject rawToJson(const RawParameters &raw)
{
    QJsonObject o;
    if (raw.dims)
        o[QLatin1String("dims")] = QJsonArray { raw.dims->x, raw.dims->y, raw.dims->z };
    if (raw.type)
        o[QLatin1String("type")] = voxelTypeName(*raw.type);
    if (raw.bigEndian)
        o[QLatin1String("bigEndian")] = *raw.bigEndian;
    if (raw.headerSkip)
        o[QLatin1String("headerSkip")] = double(*raw.headerSkip);
    if (raw.spacing)
        o[QLatin1String("spacing")] = vec(*raw.spacing);
    return o;
}

bool rawFromJson(Reader &r, const QJsonObject &o, RawParameters *raw)
{
    const QString where = QStringLiteral("volume.raw");
    if (o.contains(QLatin1String("dims"))) {
        glm::dvec3 d;
        if (!r.vector(o.value(QLatin1String("dims")), &d, where + QStringLiteral(".dims")))
            return false;
        if (glm::any(glm::lessThan(d, glm::dvec3(1.0))) || glm::any(glm::greaterThan(d, glm::dvec3(1 << 20)))
            || d != glm::floor(d))
            return r.fail(QStringLiteral("volume.raw.dims must be positive integers"));
        raw->dims = glm::ivec3(d);
    }
    if (o.contains(QLatin1String("type"))) {
        QString name;
        if (!r.string(o, "type", &name, where))
            return false;
        raw->type = voxelTypeFromName(name);
        if (!raw->type)
            return r.fail(QStringLiteral("volume.raw.type \"%1\" is not a voxel type").arg(name));
    }
    if (o.contains(QLatin1String("bigEndian"))) {
        bool b = false;
        if (!r.boolean(o, "bigEndian", &b, where))
            return false;
        raw->bigEndian = b;
    }
    if (o.contains(QLatin1String("headerSkip"))) {
        double skip = 0;
        if (!r.number(o, "headerSkip", &skip, where) || skip < 0 || skip != std::floor(skip) || skip > 9e15)
            return r.fail(QStringLiteral("volume.raw.headerSkip must be a byte count"));
        raw->headerSkip = std::int64_t(skip);
    }
    if (o.contains(QLatin1String("spacing"))) {
        glm::dvec3 s;
        if (!r.vector(o, "spacing", &s, where))
            return false;
        if (glm::any(glm::lessThanEqual(s, glm::dvec3(0.0))))
            return r.fail(QStringLiteral("volume.raw.spacing must be positive"));
        raw->spacing = s;
    }
    return true;
}

QJsonObject cameraToJson(const Camera &c)
{
    return { { QLatin1String("position"), vec(c.position) }, { QLatin1String("focalPoint"), vec(c.focalPoint) },
        { QLatin1String("viewUp"), vec(c.viewUp) }, { QLatin1String("viewAngleDeg"), c.viewAngleDeg },
        { QLatin1String("orthographic"), c.orthographic }, { QLatin1String("parallelScale"), c.parallelScale } };
}

bool cameraFromJson(Reader &r, const QJsonObject &o, Camera *c)
{
    const QString w = QStringLiteral("camera");
    if (!(r.vector(o, "position", &c->position, w) && r.vector(o, "focalPoint", &c->focalPoint, w)
            && r.vector(o, "viewUp", &c->viewUp, w) && r.number(o, "viewAngleDeg", &c->viewAngleDeg, w)
            && r.boolean(o, "orthographic", &c->orthographic, w) && r.number(o, "parallelScale", &c->parallelScale, w)))
        return false;
    // A camera without a view direction or an up that is not across it has no view matrix: every ray and pick
    // would be NaN (and a NaN pick converted to a voxel index is undefined behaviour).
    const glm::dvec3 d = c->focalPoint - c->position;
    const double along = glm::length(d), up = glm::length(c->viewUp);
    if (!(along > 1e-9) || !std::isfinite(along) || !(up > 1e-9) || !std::isfinite(up)
        || !(glm::length(glm::cross(d / along, c->viewUp / up)) > 1e-6))
        return r.fail(QStringLiteral("camera: position and focalPoint must differ and viewUp must cross the view"));
    if (!(c->viewAngleDeg > 0.0 && c->viewAngleDeg < 180.0) || !(c->parallelScale > 0.0))
        return r.fail(QStringLiteral("camera: viewAngleDeg must be in (0, 180) and parallelScale positive"));
    return true;
}

const char *const kBlendNames[] = { "composite", "maximum", "minimum", "average", "isosurface" };

QJsonObject settingsToJson(const RenderSettings &s)
{
    const ShadingMaterial &m = s.material;
    return {
        { QLatin1String("blendMode"), QLatin1String(kBlendNames[int(s.blendMode)]) },
        { QLatin1String("isoValue"), s.isoValue },
        { QLatin1String("shading"), s.shading },
        { QLatin1String("material"),
            QJsonObject { { QLatin1String("ambient"), m.ambient }, { QLatin1String("diffuse"), m.diffuse },
                { QLatin1String("specular"), m.specular }, { QLatin1String("specularPower"), m.specularPower } } },
        { QLatin1String("jitter"), s.jitter },
        { QLatin1String("emptySpaceSkipping"), s.emptySpaceSkipping },
        { QLatin1String("sampleDistance"), s.sampleDistance },
        { QLatin1String("opacityUnitDistance"), s.opacityUnitDistance },
        { QLatin1String("crop"),
            QJsonObject { { QLatin1String("enabled"), s.crop.enabled }, { QLatin1String("min"), vec(s.crop.min) },
                { QLatin1String("max"), vec(s.crop.max) } } },
        { QLatin1String("clip"),
            QJsonObject { { QLatin1String("enabled"), s.clip.enabled }, { QLatin1String("point"), vec(s.clip.point) },
                { QLatin1String("normal"), vec(s.clip.normal) } } },
        { QLatin1String("targetFrameMs"), s.targetFrameMs },
        { QLatin1String("inverseIterations"), s.inverseIterations },
        { QLatin1String("background"), vec(glm::dvec3(s.background)) },
    };
}

bool floatField(Reader &r, const QJsonObject &o, const char *key, float *out, const QString &where)
{
    double d = *out;
    if (!r.number(o, key, &d, where))
        return false;
    if (!fitsValueType<float>(d))
        return r.fail(QStringLiteral("%1.%2 is out of range").arg(where, QLatin1String(key)));
    *out = float(d);
    return true;
}

bool settingsFromJson(Reader &r, const QJsonObject &o, RenderSettings *s)
{
    const QString w = QStringLiteral("renderSettings");
    if (o.contains(QLatin1String("blendMode"))) {
        const QString name = o.value(QLatin1String("blendMode")).toString();
        int found = -1;
        for (int i = 0; i < 5; ++i)
            if (name == QLatin1String(kBlendNames[i]))
                found = i;
        if (found < 0)
            return r.fail(QStringLiteral("renderSettings.blendMode \"%1\" is not a blend mode").arg(name));
        s->blendMode = BlendMode(found);
    }
    QJsonObject mat, crop, clip;
    const bool ok = r.number(o, "isoValue", &s->isoValue, w) && r.boolean(o, "shading", &s->shading, w)
        && r.object(o, "material", &mat, w)
        && floatField(r, mat, "ambient", &s->material.ambient, w + QStringLiteral(".material"))
        && floatField(r, mat, "diffuse", &s->material.diffuse, w + QStringLiteral(".material"))
        && floatField(r, mat, "specular", &s->material.specular, w + QStringLiteral(".material"))
        && floatField(r, mat, "specularPower", &s->material.specularPower, w + QStringLiteral(".material"))
        && r.boolean(o, "jitter", &s->jitter, w) && r.boolean(o, "emptySpaceSkipping", &s->emptySpaceSkipping, w)
        && r.number(o, "sampleDistance", &s->sampleDistance, w)
        && r.number(o, "opacityUnitDistance", &s->opacityUnitDistance, w) && r.object(o, "crop", &crop, w)
        && r.boolean(crop, "enabled", &s->crop.enabled, w + QStringLiteral(".crop"))
        && r.vector(crop, "min", &s->crop.min, w + QStringLiteral(".crop"))
        && r.vector(crop, "max", &s->crop.max, w + QStringLiteral(".crop")) && r.object(o, "clip", &clip, w)
        && r.boolean(clip, "enabled", &s->clip.enabled, w + QStringLiteral(".clip"))
        && r.vector(clip, "point", &s->clip.point, w + QStringLiteral(".clip"))
        && r.vector(clip, "normal", &s->clip.normal, w + QStringLiteral(".clip"))
        && r.number(o, "targetFrameMs", &s->targetFrameMs, w)
        && r.integer(o, "inverseIterations", &s->inverseIterations, w) && r.vector(o, "background", &s->background, w);
    if (!ok)
        return false;
    // Both distances are fractions of the smallest voxel spacing. A tiny sample distance is a frame that never
    // ends (1e-9 would take billions of samples per ray and hang the GPU), so a session is held to what a person
    // could mean: 1/100 to 100 voxels per sample.
    if (!(s->sampleDistance >= 0.01 && s->sampleDistance <= 100.0)
        || !(s->opacityUnitDistance >= 0.01 && s->opacityUnitDistance <= 100.0) || s->inverseIterations < 0
        || s->inverseIterations > 64)
        return r.fail(QStringLiteral(
            "renderSettings: sampleDistance and opacityUnitDistance must be in 0.01..100 and inverseIterations 0..64"));
    return true;
}

} // namespace

QByteArray Session::toJson() const
{
    QJsonObject volume { { QLatin1String("source"), volumeSource } };
    if (!loadOptions.seriesId.isEmpty())
        volume[QLatin1String("seriesId")] = loadOptions.seriesId;
    const QJsonObject raw = rawToJson(loadOptions.raw);
    if (!raw.isEmpty())
        volume[QLatin1String("raw")] = raw;
    QJsonObject window { { QLatin1String("geometry"), QString::fromLatin1(windowGeometry.toBase64()) },
        { QLatin1String("state"), QString::fromLatin1(windowState.toBase64()) },
        { QLatin1String("maximisedView"), maximisedView } };
    if (!layout.isEmpty())
        window[QLatin1String("layout")] = layout;
    QJsonObject root {
        { QLatin1String("format"), QLatin1String(kFormat) },
        { QLatin1String("version"), kVersion },
        { QLatin1String("volume"), volume },
        { QLatin1String("transferFunction"), QJsonDocument::fromJson(transferFunction.toJson()).object() },
        { QLatin1String("camera"), cameraToJson(camera) },
        { QLatin1String("renderSettings"), settingsToJson(renderSettings) },
        { QLatin1String("window"), window },
    };
    if (!deformationFile.isEmpty())
        root[QLatin1String("deformation")] = deformationFile;
    if (crosshair)
        root[QLatin1String("crosshair")] = vec(*crosshair);
    return QJsonDocument(root).toJson(QJsonDocument::Indented);
}

std::optional<Session> Session::fromJson(const QByteArray &json, QString *error)
{
    auto failWith = [error](const QString &why) {
        if (error)
            *error = why;
        return std::nullopt;
    };
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return failWith(
            QStringLiteral("not JSON: %1 at offset %2").arg(parseError.errorString()).arg(parseError.offset));
    if (!doc.isObject())
        return failWith(QStringLiteral("not a Palpate session (the top level must be an object)"));
    const QJsonObject root = doc.object();
    if (root.value(QLatin1String("format")).toString() != QLatin1String(kFormat))
        return failWith(
            QStringLiteral("not a Palpate session (\"format\" must be \"%1\")").arg(QLatin1String(kFormat)));
    const int version = root.value(QLatin1String("version")).toInt(-1);
    if (version < 1 || version > kVersion)
        return failWith(QStringLiteral("session version %1 is not supported (this Palpate reads up to %2)")
                            .arg(version)
                            .arg(kVersion));

    Session s;
    Reader r;
    const QString top = QStringLiteral("session");
    QJsonObject volume, raw, camera, settings, window;
    if (!r.object(root, "volume", &volume, top, true)
        || !r.string(volume, "source", &s.volumeSource, QStringLiteral("volume"))
        || !r.string(volume, "seriesId", &s.loadOptions.seriesId, QStringLiteral("volume"))
        || !r.object(volume, "raw", &raw, QStringLiteral("volume")) || !rawFromJson(r, raw, &s.loadOptions.raw)
        || !r.object(root, "camera", &camera, top) || !cameraFromJson(r, camera, &s.camera)
        || !r.object(root, "renderSettings", &settings, top) || !settingsFromJson(r, settings, &s.renderSettings)
        || !r.string(root, "deformation", &s.deformationFile, top) || !r.object(root, "window", &window, top)
        || !r.base64(window, "geometry", &s.windowGeometry, QStringLiteral("window"))
        || !r.base64(window, "state", &s.windowState, QStringLiteral("window"))
        || !r.integer(window, "maximisedView", &s.maximisedView, QStringLiteral("window"))
        || !r.string(window, "layout", &s.layout, QStringLiteral("window")))
        return failWith(r.error);
    if (s.volumeSource.isEmpty())
        return failWith(QStringLiteral("volume.source is missing"));
    if (root.contains(QLatin1String("crosshair"))) {
        glm::dvec3 c;
        if (!r.vector(root.value(QLatin1String("crosshair")), &c, QStringLiteral("crosshair")))
            return failWith(r.error);
        s.crosshair = c;
    }
    QJsonObject tf;
    if (!r.object(root, "transferFunction", &tf, top, true))
        return failWith(r.error);
    QString tfError;
    const auto parsed = TransferFunction::fromJson(QJsonDocument(tf).toJson(QJsonDocument::Compact), &tfError);
    if (!parsed)
        return failWith(QStringLiteral("transferFunction: %1").arg(tfError));
    s.transferFunction = *parsed;
    return s;
}

bool Session::operator==(const Session &o) const
{
    const RawParameters &a = loadOptions.raw, &b = o.loadOptions.raw;
    return volumeSource == o.volumeSource && loadOptions.seriesId == o.loadOptions.seriesId && a.dims == b.dims
        && a.type == b.type && a.bigEndian == b.bigEndian && a.headerSkip == b.headerSkip && a.spacing == b.spacing
        && transferFunction == o.transferFunction && camera == o.camera && renderSettings == o.renderSettings
        && deformationFile == o.deformationFile && crosshair == o.crosshair && windowGeometry == o.windowGeometry
        && windowState == o.windowState && maximisedView == o.maximisedView && layout == o.layout;
}

} // namespace palpate
