#pragma once

#include "MapTool.h"

#include <QPointF>

namespace patrol {

// The default tool: drag with the left (or middle) button to pan. Wheel zoom and the keyboard are
// left to the view's default handling.
class PanZoomTool : public MapTool
{
    Q_OBJECT
public:
    explicit PanZoomTool(MapView *view);

    QCursor cursor() const override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void deactivate() override;

private:
    bool m_dragging = false;
    QPointF m_last;
};

} // namespace patrol
