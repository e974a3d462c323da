// SPDX-License-Identifier: MIT
#pragma once

#include <glm/glm.hpp>

#include <QObject>

namespace palpate {

// The linked point of the inspection views, in LPS mm of the *deformed* (displayed) space: the slice views
// cut through it and the 3D view marks it.
class Crosshair : public QObject
{
    Q_OBJECT
public:
    explicit Crosshair(QObject *parent = nullptr) : QObject(parent) { setObjectName(QStringLiteral("crosshair")); }

    const glm::dvec3 &position() const { return m_position; }
    void setPosition(const glm::dvec3 &lps)
    {
        if (lps == m_position)
            return;
        m_position = lps;
        Q_EMIT positionChanged(m_position);
    }

Q_SIGNALS:
    void positionChanged(const glm::dvec3 &lps);

private:
    glm::dvec3 m_position { 0.0 };
};

} // namespace palpate
