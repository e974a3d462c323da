// SPDX-License-Identifier: MIT
#pragma once

#include "core/raycast/rendersettings.h"

#include <QOpenGLShaderProgram>
#include <QString>

#include <map>
#include <memory>

namespace palpate {

// Which variant of the ray-casting shader a frame needs. Each feature is a compile-time #define, so a
// disabled feature costs nothing in the inner loop (llvmpipe predicates branches instead of skipping them).
struct RaycastFeatures
{
    BlendMode blend = BlendMode::Composite;
    bool shading = false;
    bool deform = false;
    int inverseIterations = 6;
    bool neighbours = false; // shading from NeighbourTextures (at the rest position when deformed)
    bool skipping = false;
    bool jitter = false;
    bool clipPlane = false;
    // Deformed, but for pixels whose ray meets no deformed cell (render/deformsplitpass.h): the deformed stretch's
    // search and loop are compiled out; the rest (grown bounds, samples outside the box) stays as deformed.
    bool deformOutside = false;

    QString defines() const;
    auto operator<=>(const RaycastFeatures &) const = default;
};

// Assembles resources/shaders/raycast.{vert,frag} with their #include parts and compiles one program per
// feature set, on first use.
class RaycastProgramCache
{
public:
    QOpenGLShaderProgram *program(const RaycastFeatures &features, QString *error);
    void clear() { m_programs.clear(); }

    // The shader text with includes expanded and defines inserted; empty with *error set when a file is missing.
    static QString assemble(const QString &resourcePath, const QString &defines, QString *error);

    // Where shader `name` is read from: the embedded copy, or PALPATE_SHADER_DIR/name when that is set.
    static QString shaderPath(const QString &name);

private:
    std::map<RaycastFeatures, std::unique_ptr<QOpenGLShaderProgram>> m_programs;
};

} // namespace palpate
