#pragma once

#include "MapTool.h"

#include <QPointF>
#include <QRectF>
#include <QSize>

#include <optional>

#include <vector>

namespace patrol {

// Draws a polygon zone: click the vertices, double-click or Enter to finish, Esc to cancel,
// Backspace to remove the last vertex. A vertex that would make the outline cross itself is
// refused with a message naming it, and marked red on the map until the next vertex or Esc. The
// finished ring (world coordinates, not closed: the first vertex is not repeated) comes out of
// polygonFinished; the tool then starts afresh. While it is active, a hint on the map (and
// hintChanged, for the status bar) says what the next step is, since a first-time user drawing a
// zone has no other guide.
class ZoneDrawTool : public MapTool
{
    Q_OBJECT
public:
    explicit ZoneDrawTool(MapView *view);

    const std::vector<QPointF> &vertices() const { return m_vertices; }
    // What to do next, for the vertices placed so far.
    QString hintText() const;
    // The last refused vertex (world coordinates) while it is marked; none after Esc or a vertex.
    const std::optional<QPointF> &rejectedVertex() const { return m_rejected; }
    // Where the on-map hint is drawn, in the view's pixels (empty while the tool is inactive).
    QRectF hintRect(const QSize &viewSize) const;
    QCursor cursor() const override { return QCursor(Qt::CrossCursor); }

    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void paint(QPainter &painter, const MapViewport &viewport) override;
    void activate() override;
    void deactivate() override;

public Q_SLOTS:
    bool finish();
    void cancel();
    void removeLastVertex();

Q_SIGNALS:
    void polygonFinished(const std::vector<QPointF> &ring);
    void vertexRejected(const QString &message);
    void verticesChanged();
    // The hint for the status bar; also after a refusal is dismissed with Esc.
    void hintChanged(const QString &hint);

private:
    bool addVertex(QPointF world);
    void reject(QPointF world, const QString &message);
    void changed();

    std::vector<QPointF> m_vertices;
    std::optional<QPointF> m_rejected;
    bool m_active = false;
    QPointF m_hover;
    bool m_hasHover = false;
};

} // namespace patrol
