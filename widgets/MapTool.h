#pragma once

#include <QCursor>
#include <QObject>
#include <QPointer>

class QAction;
class QKeyEvent;
class QMouseEvent;
class QPainter;
class QWheelEvent;

namespace patrol {

class MapView;
class MapViewport;

// A pluggable way of interacting with the map, after QGIS's QgsMapTool: the MapView hands its mouse
// and key events to the active tool. A tool accepts the events it uses; the view applies its default
// handling (wheel zoom, arrow keys, +/-) to the ones it leaves ignored. A tool may paint on top of
// the map (a rubber band, the polygon being drawn) in screen coordinates.
class MapTool : public QObject
{
    Q_OBJECT
public:
    explicit MapTool(MapView *view);
    ~MapTool() override;

    MapView *view() const { return m_view; }

    // The checkable action that makes this tool active, if any; it is checked while the tool is.
    void setAction(QAction *action);
    QAction *action() const { return m_action; }

    virtual QCursor cursor() const { return QCursor(Qt::ArrowCursor); }

    // Every handler ignores the event by default.
    virtual void mousePressEvent(QMouseEvent *event);
    virtual void mouseMoveEvent(QMouseEvent *event);
    virtual void mouseReleaseEvent(QMouseEvent *event);
    virtual void mouseDoubleClickEvent(QMouseEvent *event);
    virtual void wheelEvent(QWheelEvent *event);
    virtual void keyPressEvent(QKeyEvent *event);

    // Called by the view after the map, in the view's logical pixels.
    virtual void paint(QPainter &painter, const MapViewport &viewport);

    // Called when the view makes the tool active or replaces it.
    virtual void activate();
    virtual void deactivate();

Q_SIGNALS:
    void activated();
    void deactivated();

private:
    MapView *m_view;
    QPointer<QAction> m_action;
};

} // namespace patrol
