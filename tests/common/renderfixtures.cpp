// SPDX-License-Identifier: MIT
#include "common/renderfixtures.h"

#include <QDir>
#include <QStandardPaths>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>

namespace palpate::test {

VolumePtr makeShellVolume(const glm::ivec3 &dims, VoxelType type, const glm::dvec3 &spacing,
    const glm::dmat3 &direction, double lo, double hi)
{
    VolumeGeometry g;
    g.dims = dims;
    g.spacing = spacing;
    g.direction = direction;
    g.origin = glm::dvec3(-10.0, 5.0, 2.0);
    VolumePtr v = Volume::create(g, type);
    for (int k = 0; k < dims.z; ++k)
        for (int j = 0; j < dims.y; ++j)
            for (int i = 0; i < dims.x; ++i) {
                const glm::dvec3 p = (glm::dvec3(i, j, k) + 0.5) / glm::dvec3(dims) * 2.0 - 1.0;
                const double r = glm::length(p);
                auto smooth = [](double x) {
                    const double t = std::clamp(x, 0.0, 1.0);
                    return t * t * (3.0 - 2.0 * t);
                };
                const double shell = smooth((r - 0.55) / 0.1) * smooth((0.85 - r) / 0.1);
                const double window = smooth((p.x + p.z - 0.9) / 0.2); // a hole facing +x+z
                const double blob = smooth((0.3 - glm::length(p - glm::dvec3(0.1, -0.1, 0.0))) / 0.15);
                double s = 0.85 * shell * (1.0 - window) + 0.55 * blob + 0.08 * (p.y + 1.0);
                s = std::clamp(s, 0.0, 1.0);
                v->setValue(i, j, k, lo + s * (hi - lo));
            }
    v->markModified();
    return v;
}

TransferFunction makeTestTf(double lo, double hi)
{
    const double w = hi - lo;
    TransferFunction tf;
    tf.setPoints({
        { lo, glm::vec3(0.0f), 0.0 },
        { lo + 0.25 * w, glm::vec3(0.6f, 0.2f, 0.1f), 0.0 },
        { lo + 0.5 * w, glm::vec3(0.9f, 0.6f, 0.3f), 0.15 },
        { lo + 0.8 * w, glm::vec3(1.0f, 0.95f, 0.8f), 0.7 },
        { hi, glm::vec3(1.0f), 0.9 },
    });
    return tf;
}

Camera makeObliqueCamera(const Volume &v, bool orthographic)
{
    const VolumeGeometry &g = v.geometry();
    const glm::dvec3 centre = g.indexToPhysical(glm::dvec3(g.dims - 1) * 0.5);
    const double radius = 0.5 * glm::length(g.boxSizeMm());
    Camera c;
    c.orthographic = orthographic;
    c.viewUp = glm::dvec3(0.0, 0.0, 1.0);
    c.position = centre + glm::dvec3(0.0, -1.0, 0.0);
    c.focalPoint = centre;
    c.reset(centre, radius);
    c.azimuth(35.0);
    c.elevation(25.0);
    return c;
}

QImage toQImage(const RgbaImage &img)
{
    QImage out(img.width, img.height, QImage::Format_RGB32);
    for (int y = 0; y < img.height; ++y)
        for (int x = 0; x < img.width; ++x) {
            const std::uint8_t *p = img.pixel(x, y);
            out.setPixel(x, y, qRgb(p[0], p[1], p[2]));
        }
    return out;
}

double psnr(const QImage &a, const QImage &b)
{
    if (a.size() != b.size() || a.isNull())
        return 0.0;
    double se = 0.0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            for (int d : { qRed(p) - qRed(q), qGreen(p) - qGreen(q), qBlue(p) - qBlue(q) })
                se += double(d) * double(d);
        }
    if (se == 0.0)
        return std::numeric_limits<double>::infinity();
    const double mse = se / (3.0 * double(a.width()) * double(a.height()));
    return 10.0 * std::log10(255.0 * 255.0 / mse);
}

int maxChannelDifference(const QImage &a, const QImage &b)
{
    if (a.size() != b.size() || a.isNull())
        return 255;
    int worst = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            for (int d : { qRed(p) - qRed(q), qGreen(p) - qGreen(q), qBlue(p) - qBlue(q) })
                worst = std::max(worst, std::abs(d));
        }
    return worst;
}

QString writeDiffImages(const QString &name, const QImage &a, const QImage &b)
{
    const QString dir = QDir(QStandardPaths::writableLocation(QStandardPaths::TempLocation))
                            .filePath(QStringLiteral("palpate-render-diffs"));
    QDir().mkpath(dir);
    QImage diff(a.size(), QImage::Format_RGB32);
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y);
            const QRgb q = b.pixel(x, y);
            auto d = [](int u, int v) { return std::min(255, std::abs(u - v) * 8); };
            diff.setPixel(x, y, qRgb(d(qRed(p), qRed(q)), d(qGreen(p), qGreen(q)), d(qBlue(p), qBlue(q))));
        }
    a.save(QDir(dir).filePath(name + QStringLiteral("_gl.png")));
    b.save(QDir(dir).filePath(name + QStringLiteral("_cpu.png")));
    diff.save(QDir(dir).filePath(name + QStringLiteral("_diff.png")));
    return dir;
}

bool nonBlank(const QImage &img)
{
    for (int y = 0; y < img.height(); ++y)
        for (int x = 0; x < img.width(); ++x)
            if (qGray(img.pixel(x, y)) > 8)
                return true;
    return false;
}

} // namespace palpate::test
