#include "ZoneSelectTool.h"

#include "MapView.h"
#include "grid/GeoData.h"

#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>
#include <QPolygonF>

#include <cmath>
#include <limits>

namespace patrol {

namespace {

QPolygonF polygonOf(const std::vector<QPointF> &ring)
{
    QPolygonF p;
    p.reserve(static_cast<qsizetype>(ring.size()));
    for (const QPointF &v : ring)
        p.append(v);
    return p;
}

double ringArea(const std::vector<QPointF> &ring)
{
    double twice = 0.0;
    for (size_t i = 0, n = ring.size(); i < n; ++i) {
        const QPointF &a = ring[i], &b = ring[(i + 1) % n];
        twice += a.x() * b.y() - b.x() * a.y();
    }
    return std::abs(twice) / 2.0;
}

bool contains(const ZonePolygon &zone, QPointF world)
{
    if (zone.rings.empty() || zone.rings[0].size() < 3 || !polygonOf(zone.rings[0]).containsPoint(world, Qt::OddEvenFill))
        return false;
    for (size_t h = 1; h < zone.rings.size(); ++h)
        if (polygonOf(zone.rings[h]).containsPoint(world, Qt::OddEvenFill))
            return false;
    return true;
}

double distanceToSegment(QPointF p, QPointF a, QPointF b)
{
    const QPointF ab = b - a;
    const double len2 = QPointF::dotProduct(ab, ab);
    const double t = len2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
    return QLineF(p, a + t * ab).length();
}

} // namespace

ZoneSelectTool::ZoneSelectTool(MapView *view)
    : MapTool(view)
{
}

int ZoneSelectTool::zoneAt(QPointF screen) const
{
    const MapViewport &viewport = view()->viewport();
    const QPointF world = viewport.screenToWorld(screen);
    const std::vector<ZonePolygon> &zones = view()->renderer().zones();
    int best = -1;
    double bestArea = std::numeric_limits<double>::infinity();
    for (size_t i = 0; i < zones.size(); ++i) {
        if (!contains(zones[i], world))
            continue;
        const double area = ringArea(zones[i].rings[0]);
        if (area < bestArea) {
            bestArea = area;
            best = static_cast<int>(i);
        }
    }
    if (best >= 0)
        return best;
    double nearest = grabRadius;
    for (size_t i = 0; i < zones.size(); ++i) {
        for (const std::vector<QPointF> &ring : zones[i].rings) {
            for (size_t k = 0, n = ring.size(); k < n; ++k) {
                const double d = distanceToSegment(screen, viewport.worldToScreen(ring[k]), viewport.worldToScreen(ring[(k + 1) % n]));
                if (d <= nearest) {
                    nearest = d;
                    best = static_cast<int>(i);
                }
            }
        }
    }
    return best;
}

void ZoneSelectTool::mousePressEvent(QMouseEvent *event)
{
    if (event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    m_pressed = true;
    m_dragging = false;
    m_pressPosition = m_last = event->position();
    event->accept();
}

void ZoneSelectTool::mouseMoveEvent(QMouseEvent *event)
{
    if (!m_pressed) {
        event->ignore();
        return;
    }
    if (!m_dragging && QLineF(m_pressPosition, event->position()).length() > clickSlop) {
        m_dragging = true;
        view()->setInteracting(true);
        view()->setCursor(QCursor(Qt::ClosedHandCursor));
    }
    if (m_dragging) {
        view()->panByPixels(event->position() - m_last);
        m_last = event->position();
    }
    event->accept();
}

void ZoneSelectTool::mouseReleaseEvent(QMouseEvent *event)
{
    if (!m_pressed || event->button() != Qt::LeftButton) {
        event->ignore();
        return;
    }
    m_pressed = false;
    if (m_dragging) {
        view()->panByPixels(event->position() - m_last);
        m_dragging = false;
        view()->setInteracting(false);
        view()->setCursor(cursor());
    } else {
        const int zone = zoneAt(event->position());
        if (zone >= 0)
            Q_EMIT zoneClicked(zone);
    }
    event->accept();
}

void ZoneSelectTool::keyPressEvent(QKeyEvent *event)
{
    const int selected = view()->renderer().selectedZone();
    if ((event->key() == Qt::Key_Delete || event->key() == Qt::Key_Backspace) && selected >= 0) {
        Q_EMIT deleteRequested(selected);
        event->accept();
        return;
    }
    event->ignore();
}

void ZoneSelectTool::deactivate()
{
    if (m_dragging)
        view()->setInteracting(false);
    m_pressed = m_dragging = false;
    MapTool::deactivate();
}

} // namespace patrol
