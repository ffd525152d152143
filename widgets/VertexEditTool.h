#pragma once

#include "MapTool.h"

#include <QPointF>

#include <vector>

namespace patrol {

// Edits the outer ring of the selected zone: drag a vertex to move it; double-click on an edge to
// insert a vertex there. The edit is proposed through a signal with the whole new ring (the owner
// turns it into an undoable command); a ring that would cross itself is refused with a message
// naming the vertex.
class VertexEditTool : public MapTool
{
    Q_OBJECT
public:
    explicit VertexEditTool(MapView *view);

    QCursor cursor() const override { return QCursor(Qt::PointingHandCursor); }
    // Pixels within which a press grabs a vertex or an edge.
    static constexpr double grabRadius = 8.0;

    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void paint(QPainter &painter, const MapViewport &viewport) override;
    void deactivate() override;

Q_SIGNALS:
    // zone: index in the view's zones; ring: the new outer ring.
    void vertexMoved(int zone, int vertex, const std::vector<QPointF> &ring);
    void vertexInserted(int zone, int vertex, const std::vector<QPointF> &ring);
    void editRejected(const QString &message);

private:
    const std::vector<QPointF> *selectedRing() const;
    bool accept(const std::vector<QPointF> &ring, int vertex);

    int m_dragVertex = -1;
    std::vector<QPointF> m_preview;
};

} // namespace patrol
