#include "PanZoomTool.h"

#include "MapView.h"

#include <QMouseEvent>

namespace patrol {

PanZoomTool::PanZoomTool(MapView *view)
    : MapTool(view)
{
}

QCursor PanZoomTool::cursor() const
{
    return QCursor(m_dragging ? Qt::ClosedHandCursor : Qt::OpenHandCursor);
}

void PanZoomTool::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton && event->button() != Qt::MiddleButton) {
        event->ignore();
        return;
    }
    m_dragging = true;
    m_last = event->position();
    view()->setInteracting(true);
    view()->setCursor(cursor());
    event->accept();
}

void PanZoomTool::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_dragging) {
        event->ignore();
        return;
    }
    const QPointF delta = event->position() - m_last;
    m_last = event->position();
    view()->panByPixels(delta);
    event->accept();
}

void PanZoomTool::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_dragging) {
        event->ignore();
        return;
    }
    view()->panByPixels(event->position() - m_last);
    m_dragging = false;
    view()->setInteracting(false);
    view()->setCursor(cursor());
    event->accept();
}

void PanZoomTool::deactivate()
{
    if (m_dragging) {
        m_dragging = false;
        view()->setInteracting(false);
    }
    MapTool::deactivate();
}

} // namespace patrol
