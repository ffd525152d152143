#pragma once

#include "MapRenderer.h"
#include "MapViewport.h"

#include <QFutureWatcher>
#include <QImage>
#include <QPointer>
#include <QTimer>
#include <QWidget>

#include <optional>

#include <memory>

namespace patrol {

class MapTool;
class PanZoomTool;

// The thin widget around a MapRenderer, after Marble's MarbleWidget. It keeps the viewport, caches
// the rendered layers in an image (at the screen's device pixel ratio) and renders them again only
// when the data, the style, the size or the zoom change; while a drag is in progress the cached
// image is only shifted, and rendered once more when the drag ends. Overlays (legend, scale bar,
// north arrow, the active tool's drawing) are painted on top at every paint. A zoom first shows the
// cached image scaled and renders once the zoom settles, so a wheel storm over a big city stays
// smooth. Mouse and key events go
// to the active MapTool first; the view zooms with the wheel at the cursor, pans with the arrow keys
// and zooms with +/- for the events the tool leaves ignored.
class MapView : public QWidget
{
    Q_OBJECT
public:
    explicit MapView(QWidget *parent = nullptr);
    ~MapView() override;

    const MapRenderer &renderer() const { return m_renderer; }
    void setResult(std::shared_ptr<const GridBuildResult> result);
    void setZones(std::vector<ZonePolygon> zones);
    void setSelectedZone(int index);
    void setMapStyle(const MapStyle &style);
    void setBackgrounds(std::vector<MapBackground> backgrounds);
    // A click on the legend collapses it to its title, and another opens it again; dragging it
    // moves it to the corner nearest to where it is dropped.
    void setLegendCollapsed(bool collapsed);
    bool legendCollapsed() const { return m_renderer.legendCollapsed(); }
    // The audited policy of the Dosage and Exposure layers (null: none).
    void setAudit(std::shared_ptr<const PolicyAudit> audit);
    const MapStyle &mapStyle() const { return m_renderer.style(); }

    const MapViewport &viewport() const { return m_viewport; }
    // Sets centre and scale; the size always follows the widget.
    void setViewport(const MapViewport &viewport);

    // The tool receiving events; null selects the built-in pan tool. Not owned.
    void setTool(MapTool *tool);
    MapTool *tool() const;
    PanZoomTool *panTool() const { return m_panTool; }

    // While interacting (a drag), the cached layers are shifted instead of rendered again.
    void setInteracting(bool interacting);
    bool isInteracting() const { return m_interacting; }

    // How many times the layers were rendered into the cache (for tests and benchmarks).
    int renderCount() const { return m_renderCount; }

    // In the background (after QGIS's parallel map render job), a render of the layers runs on a
    // worker thread over a snapshot of the renderer, while the GUI keeps drawing the previous
    // image shifted or scaled to the current view; the new image replaces it when it is ready.
    // Off by default (renders happen inside paintEvent, which is simplest for pixel tests).
    void setBackgroundRendering(bool on);
    bool backgroundRendering() const { return m_background; }
    // From the start of a background render until its image is taken (renderFinished).
    bool isRendering() const { return m_rendering; }

    // While the wheel (or +/-) keeps zooming, the cached image is drawn scaled and the layers are
    // rendered again only once the zoom has been still for this long.
    static constexpr int zoomSettleMs = 150;
    bool isZoomSettling() const { return m_zoomSettle.isActive(); }

    QSize sizeHint() const override { return {800, 600}; }

public Q_SLOTS:
    void panByPixels(QPointF delta);
    void zoomAt(QPointF screenPos, double factor);
    void zoomIn();
    void zoomOut();
    void zoomToExtent();
    void zoomToLayer(patrol::MapLayer layer);
    void zoomToWorldRect(const QRectF &world);
    // Marks the cache stale (e.g. after the tool changed what it paints) and schedules a repaint.
    void refresh();

Q_SIGNALS:
    void viewportChanged();
    // The cursor moved over the map: its position in the working CRS.
    void cursorMoved(QPointF world);
    void cursorLeft();
    // Files dropped onto the map (local paths).
    void filesDropped(const QStringList &paths);
    // A background render finished and its image is now the cache.
    void renderFinished();

protected:
    void paintEvent(QPaintEvent *event) override;
    void resizeEvent(QResizeEvent *event) override;
    void mousePressEvent(QMouseEvent *event) override;
    void mouseMoveEvent(QMouseEvent *event) override;
    void mouseReleaseEvent(QMouseEvent *event) override;
    void mouseDoubleClickEvent(QMouseEvent *event) override;
    void wheelEvent(QWheelEvent *event) override;
    void keyPressEvent(QKeyEvent *event) override;
    void leaveEvent(QEvent *event) override;
    void dragEnterEvent(QDragEnterEvent *event) override;
    void dropEvent(QDropEvent *event) override;

private:
    void renderCache();
    void startBackgroundRender();
    void finishBackgroundRender();
    void changeViewport(const MapViewport &viewport);

    MapRenderer m_renderer;
    MapViewport m_viewport;
    bool m_fitPending = true; // fit the data once the widget has a size
    std::optional<QPointF> m_legendPress; // where a press on the legend began (a click or a drag)
    PanZoomTool *m_panTool = nullptr;
    QPointer<MapTool> m_tool;

    QImage m_cache;
    MapViewport m_cacheViewport;
    bool m_cacheStale = true;
    bool m_interacting = false;
    int m_renderCount = 0;
    QTimer m_zoomSettle;

    bool m_background = false;
    bool m_rendering = false;
    struct RenderedImage
    {
        QImage image;
        MapViewport viewport;
        quint64 generation = 0;
    };
    QFutureWatcher<RenderedImage> m_job;
    quint64 m_generation = 0; // bumped by refresh(): a render of an older generation is stale
};

} // namespace patrol
