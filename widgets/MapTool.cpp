#include "MapTool.h"

#include "MapView.h"

#include <QAction>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QWheelEvent>

namespace patrol {

MapTool::MapTool(MapView *view)
    : QObject(view), m_view(view)
{
}

MapTool::~MapTool()
{
    if (m_view && m_view->tool() == this)
        m_view->setTool(nullptr);
}

void MapTool::setAction(QAction *action)
{
    m_action = action;
    if (m_action)
        m_action->setCheckable(true);
}

void MapTool::mousePressEvent(QMouseEvent *event) { event->ignore(); }
void MapTool::mouseMoveEvent(QMouseEvent *event) { event->ignore(); }
void MapTool::mouseReleaseEvent(QMouseEvent *event) { event->ignore(); }
void MapTool::mouseDoubleClickEvent(QMouseEvent *event) { event->ignore(); }
void MapTool::wheelEvent(QWheelEvent *event) { event->ignore(); }
void MapTool::keyPressEvent(QKeyEvent *event) { event->ignore(); }
void MapTool::paint(QPainter &, const MapViewport &) {}

void MapTool::activate()
{
    if (m_action)
        m_action->setChecked(true);
    Q_EMIT activated();
}

void MapTool::deactivate()
{
    if (m_action)
        m_action->setChecked(false);
    Q_EMIT deactivated();
}

} // namespace patrol
