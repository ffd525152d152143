#pragma once

#include "MapTool.h"
#include "ReplayOverlay.h"

namespace patrol {

// The map tool of the route replay: paints a ReplayOverlay on top of the map at every paint, and
// a click on a patrol's marker selects it (patrolClicked); every other press, drag and release goes
// to the view's pan tool, so the map still pans while replaying.
class ReplayTool : public MapTool
{
    Q_OBJECT
public:
    explicit ReplayTool(MapView *view);

    ReplayOverlay &overlay() { return m_overlay; }
    const ReplayOverlay &overlay() const { return m_overlay; }
    // Repaints the view after the overlay changed (the cached layers stay valid).
    void update();

    QCursor cursor() const override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void paint(QPainter &painter, const MapViewport &viewport) override;
    void deactivate() override;

Q_SIGNALS:
    void patrolClicked(int patrol);

private:
    ReplayOverlay m_overlay;
    bool m_panning = false;
};

} // namespace patrol
