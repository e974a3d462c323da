// SPDX-License-Identifier: MIT
#include "core/io/scivisname.h"

#include <QFileInfo>
#include <QRegularExpression>

namespace palpate {

std::optional<SciVisName> parseSciVisName(const QString &fileName)
{
    static const QRegularExpression re(QStringLiteral("^(.*)_([0-9]+)x([0-9]+)x([0-9]+)_([a-z0-9]+)\\.raw$"),
        QRegularExpression::CaseInsensitiveOption);
    const QRegularExpressionMatch m = re.match(QFileInfo(fileName).fileName());
    if (!m.hasMatch())
        return std::nullopt;
    SciVisName out;
    out.name = m.captured(1);
    for (int a = 0; a < 3; ++a) {
        bool ok = false;
        const int v = m.captured(2 + a).toInt(&ok);
        if (!ok || v <= 0)
            return std::nullopt;
        out.dims[a] = v;
    }
    const QString type = m.captured(5).toLower();
    if (type == u"float64" || type == u"double") {
        out.type = VoxelType::Float32;
        out.float64 = true;
        return out;
    }
    const std::optional<VoxelType> t = voxelTypeFromName(type);
    if (!t)
        return std::nullopt;
    out.type = *t;
    return out;
}

} // namespace palpate
