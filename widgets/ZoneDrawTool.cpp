#include "ZoneDrawTool.h"

#include "MapView.h"
#include "PolygonCheck.h"

#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>
#include <QPainter>

namespace patrol {

ZoneDrawTool::ZoneDrawTool(MapView *view)
    : MapTool(view)
{
}

bool ZoneDrawTool::addVertex(QPointF world)
{
    if (const auto crossing = PolygonCheck::crossingForNewVertex(m_vertices, world)) {
        Q_EMIT vertexRejected(tr("Vertex %1 refused: its edge would cross edge %2–%3 and make the zone self-intersecting")
                                  .arg(m_vertices.size() + 1)
                                  .arg(*crossing + 1)
                                  .arg(*crossing + 2));
        return false;
    }
    m_vertices.push_back(world);
    Q_EMIT verticesChanged();
    view()->update();
    return true;
}

void ZoneDrawTool::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    addVertex(view()->viewport().screenToWorld(event->position()));
    event->accept();
}

void ZoneDrawTool::mouseMoveEvent(QMouseEvent *event)
{
    m_hover = view()->viewport().screenToWorld(event->position());
    m_hasHover = true;
    if (!m_vertices.empty())
        view()->update();
    event->ignore();
}

void ZoneDrawTool::mouseDoubleClickEvent(QMouseEvent *event)
{
    // A real double click arrives as press, release, double-click: the press already placed the
    // last vertex. Add it only when it is not there yet (a synthetic double-click alone).
    if (event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    const MapViewport &v = view()->viewport();
    if (m_vertices.empty() || QLineF(v.worldToScreen(m_vertices.back()), event->position()).length() > 2.0) {
        if (!addVertex(v.screenToWorld(event->position()))) {
            event->accept();
            return;
        }
    }
    finish();
    event->accept();
}

void ZoneDrawTool::keyPressEvent(QKeyEvent *event)
{
    switch (event->key()) {
    case Qt::Key_Return:
    case Qt::Key_Enter: finish(); break;
    case Qt::Key_Escape: cancel(); break;
    case Qt::Key_Backspace: removeLastVertex(); break;
    default: event->ignore(); return;
    }
    event->accept();
}

bool ZoneDrawTool::finish()
{
    if (m_vertices.size() < 3) {
        Q_EMIT vertexRejected(tr("A zone needs at least 3 vertices (%1 so far)").arg(m_vertices.size()));
        return false;
    }
    if (const auto crossing = PolygonCheck::crossingForClosing(m_vertices)) {
        Q_EMIT vertexRejected(tr("Cannot close the zone: the edge from vertex %1 back to vertex 1 would cross edge %2–%3")
                                  .arg(m_vertices.size())
                                  .arg(*crossing + 1)
                                  .arg(*crossing + 2));
        return false;
    }
    const std::vector<QPointF> ring = std::move(m_vertices);
    m_vertices.clear();
    Q_EMIT verticesChanged();
    view()->update();
    Q_EMIT polygonFinished(ring);
    return true;
}

void ZoneDrawTool::cancel()
{
    m_vertices.clear();
    Q_EMIT verticesChanged();
    view()->update();
}

void ZoneDrawTool::removeLastVertex()
{
    if (m_vertices.empty())
        return;
    m_vertices.pop_back();
    Q_EMIT verticesChanged();
    view()->update();
}

void ZoneDrawTool::deactivate()
{
    cancel();
    MapTool::deactivate();
}

void ZoneDrawTool::paint(QPainter &painter, const MapViewport &viewport)
{
    if (m_vertices.empty())
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    QPolygonF line;
    for (const QPointF &p : m_vertices)
        line << viewport.worldToScreen(p);
    const QColor colour(0xd6, 0x27, 0x7f);
    painter.setPen(QPen(colour, 2.0));
    painter.drawPolyline(line);
    if (m_hasHover) {
        QPen rubber(colour, 1.5, Qt::DashLine);
        painter.setPen(rubber);
        const QPointF hover = viewport.worldToScreen(m_hover);
        painter.drawLine(line.last(), hover);
        if (line.size() >= 2)
            painter.drawLine(hover, line.first());
    }
    painter.setPen(QPen(colour, 1.0));
    painter.setBrush(Qt::white);
    for (const QPointF &p : line)
        painter.drawRect(QRectF(p - QPointF(3.5, 3.5), QSizeF(7, 7)));
    painter.restore();
}

} // namespace patrol
