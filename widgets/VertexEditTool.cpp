#include "VertexEditTool.h"

#include "MapView.h"
#include "PolygonCheck.h"

#include <QLineF>
#include <QMouseEvent>
#include <QPainter>

namespace patrol {

namespace {
double distanceToSegment(QPointF p, QPointF a, QPointF b, QPointF *closest)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    *closest = a + t * ab;
    return QLineF(p, *closest).length();
}
} // namespace

VertexEditTool::VertexEditTool(MapView *view)
    : MapTool(view)
{
}

const std::vector<QPointF> *VertexEditTool::selectedRing() const
{
    const int z = view()->renderer().selectedZone();
    const auto &zones = view()->renderer().zones();
    if (z < 0 || z >= static_cast<int>(zones.size()) || zones[static_cast<size_t>(z)].rings.empty())
        return nullptr;
    return &zones[static_cast<size_t>(z)].rings[0];
}

bool VertexEditTool::accept(const std::vector<QPointF> &ring, int vertex)
{
    if (const auto bad = PolygonCheck::firstSelfIntersection(ring)) {
        Q_EMIT editRejected(tr("Edit refused at vertex %1: the zone would cross itself (at vertex %2)").arg(vertex + 1).arg(*bad + 1));
        return false;
    }
    return true;
}

void VertexEditTool::mousePressEvent(QMouseEvent *event)
{
    const auto *ring = selectedRing();
    if (event->button() != Qt::LeftButton || !ring) {
        event->ignore();
        return;
    }
    const MapViewport &v = view()->viewport();
    int best = -1;
    double bestDistance = grabRadius;
    for (size_t i = 0; i < ring->size(); ++i) {
        const double d = QLineF(v.worldToScreen((*ring)[i]), event->position()).length();
        if (d <= bestDistance) {
            best = static_cast<int>(i);
            bestDistance = d;
        }
    }
    if (best < 0) {
        event->ignore(); // leave it to the view (nothing) so a click elsewhere does no harm
        return;
    }
    m_dragVertex = best;
    m_preview = *ring;
    view()->setInteracting(true);
    event->accept();
}

void VertexEditTool::mouseMoveEvent(QMouseEvent *event)
{
    if (m_dragVertex < 0) {
        event->ignore();
        return;
    }
    m_preview[static_cast<size_t>(m_dragVertex)] = view()->viewport().screenToWorld(event->position());
    view()->update();
    event->accept();
}

void VertexEditTool::mouseReleaseEvent(QMouseEvent *event)
{
    if (m_dragVertex < 0) {
        event->ignore();
        return;
    }
    const int vertex = m_dragVertex;
    m_preview[static_cast<size_t>(vertex)] = view()->viewport().screenToWorld(event->position());
    std::vector<QPointF> ring = std::move(m_preview);
    m_preview.clear();
    m_dragVertex = -1;
    view()->setInteracting(false);
    const int zone = view()->renderer().selectedZone();
    const auto *before = selectedRing();
    if (before && ring != *before && accept(ring, vertex))
        Q_EMIT vertexMoved(zone, vertex, ring);
    view()->update();
    event->accept();
}

void VertexEditTool::mouseDoubleClickEvent(QMouseEvent *event)
{
    const auto *ring = selectedRing();
    if (event->button() != Qt::LeftButton || !ring || ring->size() < 2) {
        event->ignore();
        return;
    }
    const MapViewport &v = view()->viewport();
    int bestEdge = -1;
    double bestDistance = grabRadius;
    QPointF bestPoint;
    for (size_t i = 0; i < ring->size(); ++i) {
        QPointF closest;
        const double d = distanceToSegment(event->position(), v.worldToScreen((*ring)[i]), v.worldToScreen((*ring)[(i + 1) % ring->size()]), &closest);
        if (d <= bestDistance) {
            bestEdge = static_cast<int>(i);
            bestDistance = d;
            bestPoint = closest;
        }
    }
    if (bestEdge < 0) {
        event->ignore();
        return;
    }
    std::vector<QPointF> next = *ring;
    const int vertex = bestEdge + 1;
    next.insert(next.begin() + vertex, v.screenToWorld(bestPoint));
    if (accept(next, vertex))
        Q_EMIT vertexInserted(view()->renderer().selectedZone(), vertex, next);
    event->accept();
}

void VertexEditTool::paint(QPainter &painter, const MapViewport &viewport)
{
    if (m_preview.empty())
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    QPolygonF polygon;
    for (const QPointF &p : m_preview)
        polygon << viewport.worldToScreen(p);
    painter.setPen(QPen(QColor(0xd6, 0x27, 0x7f), 1.5, Qt::DashLine));
    painter.setBrush(Qt::NoBrush);
    painter.drawPolygon(polygon);
    painter.restore();
}

void VertexEditTool::deactivate()
{
    if (m_dragVertex >= 0) {
        m_dragVertex = -1;
        m_preview.clear();
        view()->setInteracting(false);
    }
    MapTool::deactivate();
}

} // namespace patrol
