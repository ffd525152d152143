#pragma once

#include "MapTool.h"

#include <QPointF>

#include <vector>

namespace patrol {

// Draws a polygon zone: click the vertices, double-click or Enter to finish, Esc to cancel,
// Backspace to remove the last vertex. A vertex that would make the outline cross itself is
// refused with a message naming it. The finished ring (world coordinates, not closed: the first
// vertex is not repeated) comes out of polygonFinished; the tool then starts afresh.
class ZoneDrawTool : public MapTool
{
    Q_OBJECT
public:
    explicit ZoneDrawTool(MapView *view);

    const std::vector<QPointF> &vertices() const { return m_vertices; }
    QCursor cursor() const override { return QCursor(Qt::CrossCursor); }

    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void paint(QPainter &painter, const MapViewport &viewport) override;
    void deactivate() override;

public Q_SLOTS:
    bool finish();
    void cancel();
    void removeLastVertex();

Q_SIGNALS:
    void polygonFinished(const std::vector<QPointF> &ring);
    void vertexRejected(const QString &message);
    void verticesChanged();

private:
    bool addVertex(QPointF world);

    std::vector<QPointF> m_vertices;
    QPointF m_hover;
    bool m_hasHover = false;
};

} // namespace patrol
