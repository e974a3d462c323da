// SPDX-License-Identifier: MIT
#pragma once

#include <QWidget>

namespace palpate {

class ProbeTool;
class VolumeView;

// The probe drawn over the 3D view: a translucent disc with a ring of the sphere's projected radius at the
// probe centre. A transparent child widget painted with QPainter, so moving the probe costs no GL frame and
// the volume view's renderer needs no changes; mouse events pass through to the view.
class ProbeOverlay : public QWidget
{
    Q_OBJECT
public:
    explicit ProbeOverlay(VolumeView *view);

    void setProbe(const ProbeTool *probe); // null hides it
    const ProbeTool *probe() const { return m_probe; }

protected:
    void paintEvent(QPaintEvent *event) override;
    bool eventFilter(QObject *watched, QEvent *event) override;

private:
    VolumeView *m_view;
    const ProbeTool *m_probe = nullptr;
};

} // namespace palpate
