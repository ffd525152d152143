#pragma once

#include "MapTool.h"

#include <QPointF>

namespace patrol {

struct ZonePolygon;

// Click a zone to select it: the zone whose area contains the point (the smallest one, when zones
// are nested), else the zone whose outline passes within grabRadius pixels. Dragging pans, as
// with the pan tool, so the analyst can select and move around without switching tools. Delete
// (or Backspace) asks to delete the selected zone.
class ZoneSelectTool : public MapTool
{
    Q_OBJECT
public:
    explicit ZoneSelectTool(MapView *view);

    static constexpr double grabRadius = 6.0;
    // Pixels the mouse may move between press and release for a click (more is a drag).
    static constexpr double clickSlop = 4.0;

    // The zone (index in the view's zones) under `screen`, or -1.
    int zoneAt(QPointF screen) const;

    QCursor cursor() const override { return QCursor(Qt::ArrowCursor); }
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void deactivate() override;

Q_SIGNALS:
    void zoneClicked(int zone);
    void deleteRequested(int zone);

private:
    bool m_pressed = false;
    bool m_dragging = false;
    QPointF m_pressPosition;
    QPointF m_last;
};

} // namespace patrol
