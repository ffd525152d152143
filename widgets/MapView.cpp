#include "MapView.h"

#include "MapTool.h"
#include "PanZoomTool.h"

#include <QDragEnterEvent>
#include <QDropEvent>
#include <QKeyEvent>
#include <QMimeData>
#include <QMouseEvent>
#include <QPainter>
#include <QtConcurrent/QtConcurrentRun>
#include <QWheelEvent>

#include <cmath>

namespace patrol {

namespace {
constexpr double keyZoomFactor = 1.5;
constexpr double keyPanPixels = 80.0;
} // namespace

MapView::MapView(QWidget *parent)
    : QWidget(parent)
{
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAcceptDrops(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    m_viewport = MapViewport(QPointF(0, 0), 1.0, size());
    m_panTool = new PanZoomTool(this);
    setTool(nullptr);
    m_zoomSettle.setSingleShot(true);
    m_zoomSettle.setInterval(zoomSettleMs);
    connect(&m_zoomSettle, &QTimer::timeout, this, qOverload<>(&QWidget::update));
    connect(&m_job, &QFutureWatcher<RenderedImage>::finished, this, &MapView::finishBackgroundRender);
}

MapView::~MapView()
{
    m_tool = nullptr;
    // The tools are children, and their destructors ask the view whether they are its tool: they
    // go now, while this is still a MapView, not from ~QWidget, when it no longer is.
    qDeleteAll(findChildren<MapTool *>(Qt::FindDirectChildrenOnly));
    m_job.waitForFinished(); // the job only holds its own snapshot, but must not outlive the view's thread pool use
}

void MapView::setBackgroundRendering(bool on)
{
    m_background = on;
    refresh();
}

void MapView::setResult(std::shared_ptr<const GridBuildResult> result)
{
    m_renderer.setResult(std::move(result));
    refresh();
    if (m_fitPending && !m_renderer.extent().isNull() && !size().isEmpty())
        zoomToExtent();
}

void MapView::setZones(std::vector<ZonePolygon> zones)
{
    m_renderer.setZones(std::move(zones));
    refresh();
}

void MapView::setSelectedZone(int index)
{
    m_renderer.setSelectedZone(index);
    refresh();
}

void MapView::setMapStyle(const MapStyle &style)
{
    m_renderer.setStyle(style);
    refresh();
}

void MapView::setBackgrounds(std::vector<MapBackground> backgrounds)
{
    m_renderer.setBackgrounds(std::move(backgrounds));
    refresh();
}

void MapView::setAudit(std::shared_ptr<const PolicyAudit> audit)
{
    m_renderer.setAudit(std::move(audit));
    refresh();
}

void MapView::setViewport(const MapViewport &viewport)
{
    m_fitPending = false;
    changeViewport(viewport.withSize(size()));
}

void MapView::changeViewport(const MapViewport &viewport)
{
    if (viewport == m_viewport)
        return;
    m_viewport = viewport;
    update();
    Q_EMIT viewportChanged();
}

void MapView::setTool(MapTool *tool)
{
    MapTool *next = tool ? tool : m_panTool;
    if (m_tool == next)
        return;
    if (m_tool)
        m_tool->deactivate();
    m_tool = next;
    m_tool->activate();
    setCursor(m_tool->cursor());
    update();
}

MapTool *MapView::tool() const
{
    return m_tool;
}

void MapView::setInteracting(bool interacting)
{
    if (m_interacting == interacting)
        return;
    m_interacting = interacting;
    update();
}

void MapView::panByPixels(QPointF delta)
{
    if (delta.isNull())
        return;
    m_fitPending = false;
    changeViewport(m_viewport.panned(delta));
}

void MapView::zoomAt(QPointF screenPos, double factor)
{
    m_fitPending = false;
    if (!m_cache.isNull())
        m_zoomSettle.start();
    changeViewport(m_viewport.zoomedAt(screenPos, factor));
}

void MapView::zoomIn()
{
    zoomAt(QPointF(width() / 2.0, height() / 2.0), keyZoomFactor);
}

void MapView::zoomOut()
{
    zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.0 / keyZoomFactor);
}

void MapView::zoomToExtent()
{
    zoomToWorldRect(m_renderer.extent());
}

void MapView::zoomToLayer(MapLayer layer)
{
    zoomToWorldRect(m_renderer.layerExtent(layer));
}

void MapView::zoomToWorldRect(const QRectF &world)
{
    if (world.isNull())
        return;
    if (size().isEmpty()) {
        m_fitPending = true;
        return;
    }
    m_fitPending = false;
    // The legend covers a corner: the data go beside it or above it when they still show at
    // least 80 % as large there (a click folds the legend away otherwise).
    const MapViewport fitted = m_renderer.fittingBesideLegend(world, size(), font(), 0.8);
    changeViewport(fitted);
}

void MapView::refresh()
{
    m_cacheStale = true;
    ++m_generation;
    update();
}

void MapView::renderCache()
{
    const double dpr = devicePixelRatioF();
    const QSize pixels(static_cast<int>(std::ceil(width() * dpr)), static_cast<int>(std::ceil(height() * dpr)));
    if (m_cache.size() != pixels)
        m_cache = QImage(pixels, QImage::Format_ARGB32_Premultiplied);
    m_cache.setDevicePixelRatio(dpr);
    QPainter painter(&m_cache);
    m_renderer.renderBackground(painter, m_viewport);
    m_renderer.renderLayers(painter, m_viewport);
    painter.end();
    m_cacheViewport = m_viewport;
    m_cacheStale = false;
    ++m_renderCount;
}

void MapView::startBackgroundRender()
{
    if (m_rendering)
        return; // finishBackgroundRender() schedules the next one
    m_rendering = true;
    const double dpr = devicePixelRatioF();
    const QSize pixels(static_cast<int>(std::ceil(width() * dpr)), static_cast<int>(std::ceil(height() * dpr)));
    // A copy: the GUI may change the renderer (new result, zones, style) while the job runs. The
    // heavy members (result, heat image) are shared, so the copy is cheap.
    auto snapshot = std::make_shared<const MapRenderer>(m_renderer);
    const MapViewport viewport = m_viewport;
    const quint64 generation = m_generation;
    m_job.setFuture(QtConcurrent::run([snapshot, viewport, generation, pixels, dpr] {
        RenderedImage out;
        out.image = QImage(pixels, QImage::Format_ARGB32_Premultiplied);
        out.image.setDevicePixelRatio(dpr);
        QPainter painter(&out.image);
        snapshot->renderBackground(painter, viewport);
        snapshot->renderLayers(painter, viewport);
        painter.end();
        out.viewport = viewport;
        out.generation = generation;
        return out;
    }));
}

void MapView::finishBackgroundRender()
{
    const RenderedImage rendered = m_job.result();
    m_rendering = false;
    m_cache = rendered.image;
    m_cacheViewport = rendered.viewport;
    m_cacheStale = rendered.generation != m_generation;
    ++m_renderCount;
    Q_EMIT renderFinished();
    update(); // draws it, and starts the next render if the view moved on meanwhile
}

void MapView::paintEvent(QPaintEvent *)
{
    const bool sameSize = !m_cache.isNull() && m_cacheViewport.size() == m_viewport.size() && m_cache.devicePixelRatio() == devicePixelRatioF();
    const bool sameScale = sameSize && m_cacheViewport.metresPerPixel() == m_viewport.metresPerPixel();
    const bool preview = sameSize && !m_cacheStale && (m_interacting || m_zoomSettle.isActive());
    if (!preview && (m_cacheStale || !sameScale || m_cacheViewport.centre() != m_viewport.centre())) {
        if (m_background)
            startBackgroundRender();
        else
            renderCache();
    }

    QPainter painter(this);
    if (m_cache.isNull()) {
        m_renderer.renderBackground(painter, m_viewport);
        m_renderer.renderOverlays(painter, m_viewport);
        if (m_tool)
            m_tool->paint(painter, m_viewport);
        return;
    }
    // Where the cached image lies now: shifted while dragging, scaled while a zoom settles.
    const QRectF target(m_viewport.worldToScreen(m_cacheViewport.screenToWorld(QPointF(0, 0))),
                        m_viewport.worldToScreen(m_cacheViewport.screenToWorld(QPointF(m_cacheViewport.size().width(), m_cacheViewport.size().height()))));
    if (target != QRectF(QPointF(0, 0), m_viewport.size()))
        m_renderer.renderBackground(painter, m_viewport);
    if (target.size() == QSizeF(m_viewport.size())) {
        painter.drawImage(target.topLeft(), m_cache);
    } else {
        painter.setRenderHint(QPainter::SmoothPixmapTransform, true);
        painter.drawImage(target, m_cache);
    }
    m_renderer.renderOverlays(painter, m_viewport);
    if (m_tool)
        m_tool->paint(painter, m_viewport);
}

void MapView::resizeEvent(QResizeEvent *)
{
    m_viewport = m_viewport.withSize(size());
    if (m_fitPending && !m_renderer.extent().isNull()) {
        zoomToExtent();
        m_fitPending = true; // keep fitting until the user moves the map (the window is still settling)
    }
    refresh();
    Q_EMIT viewportChanged();
}

void MapView::setLegendCollapsed(bool collapsed)
{
    if (collapsed == m_renderer.legendCollapsed())
        return;
    m_renderer.setLegendCollapsed(collapsed);
    update(); // the legend is an overlay: the cached layers stay
}

void MapView::mousePressEvent(QMouseEvent *event)
{
    if (event->button() == Qt::LeftButton && m_renderer.legendBox(font(), size()).contains(event->position())) {
        m_legendPress = event->position();
        event->accept();
        return;
    }
    event->ignore();
    if (m_tool)
        m_tool->mousePressEvent(event);
}

void MapView::mouseMoveEvent(QMouseEvent *event)
{
    if (m_legendPress) {
        event->accept();
        return;
    }
    const bool overLegend = m_renderer.legendBox(font(), size()).contains(event->position());
    setToolTip(overLegend ? (m_renderer.legendCollapsed() ? tr("Click to show the legend; drag it to another corner")
                                                          : tr("Click to fold the legend away; drag it to another corner"))
                          : QString());
    Q_EMIT cursorMoved(m_viewport.screenToWorld(event->position()));
    event->ignore();
    if (m_tool)
        m_tool->mouseMoveEvent(event);
}

void MapView::mouseReleaseEvent(QMouseEvent *event)
{
    if (const std::optional<QPointF> press = std::exchange(m_legendPress, std::nullopt)) {
        const QPointF at = event->position();
        if ((at - *press).manhattanLength() < 6.0) {
            setLegendCollapsed(!m_renderer.legendCollapsed());
        } else {
            const bool left = at.x() < width() / 2.0, top = at.y() < height() / 2.0;
            m_renderer.setLegendCorner(top ? (left ? Qt::TopLeftCorner : Qt::TopRightCorner) : (left ? Qt::BottomLeftCorner : Qt::BottomRightCorner));
            update();
        }
        event->accept();
        return;
    }
    event->ignore();
    if (m_tool)
        m_tool->mouseReleaseEvent(event);
}

void MapView::mouseDoubleClickEvent(QMouseEvent *event)
{
    event->ignore();
    if (m_tool)
        m_tool->mouseDoubleClickEvent(event);
}

void MapView::wheelEvent(QWheelEvent *event)
{
    event->ignore();
    if (m_tool)
        m_tool->wheelEvent(event);
    if (event->isAccepted())
        return;
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0.0)
        zoomAt(event->position(), std::pow(1.25, steps));
    event->accept();
}

void MapView::keyPressEvent(QKeyEvent *event)
{
    event->ignore();
    if (m_tool)
        m_tool->keyPressEvent(event);
    if (event->isAccepted())
        return;
    event->accept();
    switch (event->key()) {
    case Qt::Key_Left: panByPixels(QPointF(keyPanPixels, 0)); break;
    case Qt::Key_Right: panByPixels(QPointF(-keyPanPixels, 0)); break;
    case Qt::Key_Up: panByPixels(QPointF(0, keyPanPixels)); break;
    case Qt::Key_Down: panByPixels(QPointF(0, -keyPanPixels)); break;
    case Qt::Key_Plus:
    case Qt::Key_Equal: zoomIn(); break;
    case Qt::Key_Minus: zoomOut(); break;
    default: event->ignore(); QWidget::keyPressEvent(event); break;
    }
}

void MapView::leaveEvent(QEvent *event)
{
    Q_EMIT cursorLeft();
    QWidget::leaveEvent(event);
}

void MapView::dragEnterEvent(QDragEnterEvent *event)
{
    if (event->mimeData()->hasUrls())
        event->acceptProposedAction();
}

void MapView::dropEvent(QDropEvent *event)
{
    QStringList paths;
    for (const QUrl &url : event->mimeData()->urls())
        if (url.isLocalFile())
            paths << url.toLocalFile();
    if (!paths.isEmpty()) {
        event->acceptProposedAction();
        Q_EMIT filesDropped(paths);
    }
}

} // namespace patrol
