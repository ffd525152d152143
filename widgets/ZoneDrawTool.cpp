#include "ZoneDrawTool.h"

#include "MapView.h"
#include "PolygonCheck.h"

#include <QFontMetricsF>
#include <QKeyEvent>
#include <QLineF>
#include <QMouseEvent>
#include <QPainter>

#include <algorithm>

namespace patrol {

ZoneDrawTool::ZoneDrawTool(MapView *view)
    : MapTool(view)
{
}

QString ZoneDrawTool::hintText() const
{
    const int n = static_cast<int>(m_vertices.size());
    if (n == 0)
        return tr("Draw a zone: click on the map to place its first corner (Esc cancels)");
    if (n < 3)
        return tr("Click to place corner %1 (a zone needs 3 or more) · Backspace removes the last · Esc cancels").arg(n + 1);
    return tr("Click to add corner %1 · double-click or Enter finishes the zone · Backspace removes the last · Esc cancels").arg(n + 1);
}

QRectF ZoneDrawTool::hintRect(const QSize &viewSize) const
{
    if (!m_active)
        return {};
    const QFontMetricsF metrics(view()->font());
    const double width = std::min<double>(metrics.horizontalAdvance(hintText()) + 20.0, viewSize.width() - 16.0);
    const QRectF text = metrics.boundingRect(QRectF(0, 0, width - 20.0, viewSize.height()), Qt::TextWordWrap, hintText());
    return {(viewSize.width() - width) / 2.0, 8.0, width, text.height() + 10.0};
}

void ZoneDrawTool::changed()
{
    Q_EMIT verticesChanged();
    Q_EMIT hintChanged(hintText());
    view()->update();
}

void ZoneDrawTool::reject(QPointF world, const QString &message)
{
    m_rejected = world;
    view()->update();
    Q_EMIT vertexRejected(message);
}

bool ZoneDrawTool::addVertex(QPointF world)
{
    if (const auto crossing = PolygonCheck::crossingForNewVertex(m_vertices, world)) {
        reject(world, tr("Vertex %1 refused: its edge would cross edge %2–%3 and make the zone self-intersecting")
                          .arg(m_vertices.size() + 1)
                          .arg(*crossing + 1)
                          .arg(*crossing + 2));
        return false;
    }
    m_rejected.reset();
    m_vertices.push_back(world);
    changed();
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
    case Qt::Key_Escape:
        // The first Esc dismisses a refusal; the next one drops the outline.
        if (m_rejected) {
            m_rejected.reset();
            view()->update();
            Q_EMIT hintChanged(hintText());
        } else {
            cancel();
        }
        break;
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
    m_rejected.reset();
    changed();
    Q_EMIT polygonFinished(ring);
    return true;
}

void ZoneDrawTool::cancel()
{
    m_vertices.clear();
    m_rejected.reset();
    changed();
}

void ZoneDrawTool::removeLastVertex()
{
    if (m_vertices.empty())
        return;
    m_vertices.pop_back();
    m_rejected.reset();
    changed();
}

void ZoneDrawTool::activate()
{
    m_active = true;
    MapTool::activate();
    Q_EMIT hintChanged(hintText());
    view()->update();
}

void ZoneDrawTool::deactivate()
{
    cancel();
    m_active = false;
    MapTool::deactivate();
    Q_EMIT hintChanged(QString());
}

void ZoneDrawTool::paint(QPainter &painter, const MapViewport &viewport)
{
    if (!m_active)
        return;
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing, true);
    // The hint: a light box at the top of the map.
    const QRectF box = hintRect(view()->size());
    painter.setPen(QPen(QColor(0x70, 0x70, 0x70), 1.0));
    painter.setBrush(QColor(255, 255, 255, 230));
    painter.drawRoundedRect(box, 4.0, 4.0);
    painter.setPen(Qt::black);
    painter.setFont(view()->font());
    painter.drawText(box.adjusted(10, 5, -10, -5), Qt::AlignCenter | Qt::TextWordWrap, hintText());
    // A refused vertex: a red ring with a cross where the click was.
    if (m_rejected) {
        const QPointF at = viewport.worldToScreen(*m_rejected);
        painter.setPen(QPen(QColor(0xd0, 0x10, 0x10), 2.5));
        painter.setBrush(Qt::NoBrush);
        painter.drawEllipse(at, 7.0, 7.0);
        painter.drawLine(at + QPointF(-4, -4), at + QPointF(4, 4));
        painter.drawLine(at + QPointF(-4, 4), at + QPointF(4, -4));
    }
    painter.restore();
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
