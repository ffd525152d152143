#include "ReplayTool.h"

#include "MapView.h"
#include "PanZoomTool.h"

#include <QMouseEvent>

namespace patrol {

ReplayTool::ReplayTool(MapView *view)
    : MapTool(view)
{
}

void ReplayTool::update()
{
    if (view())
        view()->update();
}

QCursor ReplayTool::cursor() const
{
    return view() && view()->panTool() ? view()->panTool()->cursor() : QCursor(Qt::ArrowCursor);
}

void ReplayTool::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton) {
        const int patrol = m_overlay.patrolAt(view()->viewport(), event->position());
        if (patrol >= 0) {
            event->accept();
            Q_EMIT patrolClicked(patrol);
            return;
        }
    }
    m_panning = true;
    view()->panTool()->mousePressEvent(event);
}

void ReplayTool::mouseMoveEvent(QMouseEvent *event)
{
    if (m_panning)
        view()->panTool()->mouseMoveEvent(event);
}

void ReplayTool::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_panning)
        view()->panTool()->mouseReleaseEvent(event);
    m_panning = false;
}

void ReplayTool::paint(QPainter &painter, const MapViewport &viewport)
{
    if (!m_overlay.replay())
        return;
    m_overlay.paint(painter, viewport);
    // The legend, scale bar and north arrow stay on top of the replay.
    if (view())
        view()->renderer().renderOverlays(painter, viewport);
}

void ReplayTool::deactivate()
{
    if (m_panning)
        view()->panTool()->deactivate();
    m_panning = false;
    MapTool::deactivate();
}

} // namespace patrol
