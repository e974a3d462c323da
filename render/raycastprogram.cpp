// SPDX-License-Identifier: MIT
#include "render/raycastprogram.h"

#include <QFile>
#include <QLoggingCategory>
#include <QRegularExpression>

Q_LOGGING_CATEGORY(lcRaycastProgram, "palpate.render.program")

namespace palpate {

QString RaycastFeatures::defines() const
{
    QString d;
    switch (blend) {
    case BlendMode::Composite:
        d += QStringLiteral("#define BLEND_COMPOSITE\n");
        break;
    case BlendMode::Maximum:
        d += QStringLiteral("#define BLEND_MIP\n");
        break;
    case BlendMode::Minimum:
        d += QStringLiteral("#define BLEND_MINIP\n");
        break;
    case BlendMode::Average:
        d += QStringLiteral("#define BLEND_AVERAGE\n");
        break;
    case BlendMode::Isosurface:
        d += QStringLiteral("#define BLEND_ISO\n");
        break;
    }
    if (shading)
        d += QStringLiteral("#define SHADING\n");
    if (deform)
        d += QStringLiteral("#define DEFORM\n#define INVERSE_ITERATIONS %1\n").arg(std::max(1, inverseIterations));
    if (neighbours)
        d += QStringLiteral("#define NEIGHBOURS\n");
    if (skipping)
        d += QStringLiteral("#define SKIPPING\n");
    if (jitter)
        d += QStringLiteral("#define JITTER\n");
    if (clipPlane)
        d += QStringLiteral("#define CLIP_PLANE\n");
    if (deform && deformOutside)
        d += QStringLiteral("#define DEFORM_OUTSIDE\n");
    return d;
}

// PALPATE_SHADER_DIR=resources/shaders reads the files from disk instead of the embedded copies, so shader
// work needs no rebuild (Inviwo does the same in development).
QString RaycastProgramCache::shaderPath(const QString &name)
{
    static const QString dir = qEnvironmentVariable("PALPATE_SHADER_DIR");
    return dir.isEmpty() ? QStringLiteral(":/shaders/") + name : dir + QLatin1Char('/') + name;
}

namespace {

bool expandIncludes(const QString &path, QString &out, int depth, QString *error)
{
    QFile f(path);
    if (depth > 8 || !f.open(QIODevice::ReadOnly)) {
        if (error)
            *error = QStringLiteral("%1: cannot read shader source").arg(path);
        return false;
    }
    static const QRegularExpression include(QStringLiteral("^\\s*#include\\s+\"([^\"]+)\"\\s*$"));
    const QStringList lines = QString::fromUtf8(f.readAll()).split(QLatin1Char('\n'));
    for (const QString &line : lines) {
        const QRegularExpressionMatch m = include.match(line);
        if (m.hasMatch()) {
            if (!expandIncludes(RaycastProgramCache::shaderPath(m.captured(1)), out, depth + 1, error))
                return false;
        } else {
            out += line;
            out += QLatin1Char('\n');
        }
    }
    return true;
}

} // namespace

QString RaycastProgramCache::assemble(const QString &resourcePath, const QString &defines, QString *error)
{
    QString text;
    if (!expandIncludes(resourcePath, text, 0, error))
        return {};
    // GLSL wants #version before anything but comments, and Qt adds its own lines at the top: move it first,
    // then the feature defines, so the files themselves can open with their licence line.
    static const QRegularExpression version(
        QStringLiteral("^\\s*#version[^\n]*\n"), QRegularExpression::MultilineOption);
    const QRegularExpressionMatch m = version.match(text);
    QString head = QStringLiteral("#version 330 core\n");
    if (m.hasMatch()) {
        head = m.captured(0).trimmed() + QLatin1Char('\n');
        text.remove(m.capturedStart(0), m.capturedLength(0));
    }
    text = head + defines + QStringLiteral("#line 1\n") + text;
    return text;
}

QOpenGLShaderProgram *RaycastProgramCache::program(const RaycastFeatures &features, QString *error)
{
    auto it = m_programs.find(features);
    if (it != m_programs.end())
        return it->second.get();
    auto prog = std::make_unique<QOpenGLShaderProgram>();
    const QString vert = assemble(shaderPath(QStringLiteral("raycast.vert")), QString(), error);
    const QString frag = assemble(shaderPath(QStringLiteral("raycast.frag")), features.defines(), error);
    if (vert.isEmpty() || frag.isEmpty())
        return nullptr;
    if (!prog->addShaderFromSourceCode(QOpenGLShader::Vertex, vert)
        || !prog->addShaderFromSourceCode(QOpenGLShader::Fragment, frag) || !prog->link()) {
        if (error)
            *error = QStringLiteral("ray-casting shader (%1) failed to build: %2")
                         .arg(features.defines().simplified(), prog->log());
        qCWarning(lcRaycastProgram).noquote() << prog->log();
        return nullptr;
    }
    QOpenGLShaderProgram *raw = prog.get();
    m_programs.emplace(features, std::move(prog));
    return raw;
}

} // namespace palpate
