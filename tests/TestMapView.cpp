#include "MapTool.h"
#include "MapView.h"
#include "PanZoomTool.h"

#include <QApplication>
#include <QKeyEvent>
#include <QSignalSpy>
#include <QTest>
#include <QWheelEvent>

using namespace patrol;

namespace {

// One 50 m cell at row 40, col 20 (x [1000, 1050), y [2000, 2050)) with est 10 (the maximum, so
// viridis(1) = (253, 231, 37)), and a second at row 39, col 20 with est 0 (viridis(0) = (68, 1, 84)).
std::shared_ptr<GridBuildResult> twoCells()
{
    auto r = std::make_shared<GridBuildResult>();
    r->cellSize = 50.0;
    std::vector<GridCell> cells(2);
    cells[0] = {0, 40, 20, true, true, {}, 1, 10.0};
    cells[1] = {1, 39, 20, true, true, {}, 0, 0.0};
    r->cells = CellTable(std::move(cells));
    return r;
}

// A tool that records clicks in world coordinates and swallows the wheel.
class RecordingTool : public MapTool
{
public:
    using MapTool::MapTool;
    std::vector<QPointF> clicks;
    int wheels = 0;
    void mousePressEvent(QMouseEvent *event) override
    {
        clicks.push_back(view()->viewport().screenToWorld(event->position()));
        event->accept();
    }
    void wheelEvent(QWheelEvent *event) override
    {
        ++wheels;
        event->accept();
    }
};

void sendWheel(QWidget *widget, QPointF pos, int angle)
{
    QWheelEvent event(pos, widget->mapToGlobal(pos), QPoint(), QPoint(0, angle), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(widget, &event);
}

} // namespace

class TestMapView : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init();
    void cleanup();
    void fitsTheDataOnFirstShow();
    void wheelZoomKeepsTheCursorPoint_data();
    void wheelZoomKeepsTheCursorPoint();
    void dragPans();
    void keysPanAndZoom_data();
    void keysPanAndZoom();
    void cacheRendersOnlyOnChange();
    void paintsTheHeatMapThroughTheCache();
    void backgroundRenderReplacesTheCacheWhenReady();
    void activeToolGetsTheEvents();
    void reportsTheCursorPosition();
    void legendFoldsOnAClick();
    void legendMovesToTheCornerItIsDroppedIn_data();
    void legendMovesToTheCornerItIsDroppedIn();
    void zoomLeavesTheLegendRoom();

private:
    MapView *m_view = nullptr;
    const MapViewport m_start{QPointF(1000, 2000), 2.0, QSize(400, 300)};
};

void TestMapView::init()
{
    m_view = new MapView;
    m_view->resize(400, 300);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
    m_view->setResult(twoCells());
    m_view->setViewport(m_start);
}

void TestMapView::cleanup()
{
    delete m_view;
    m_view = nullptr;
}

void TestMapView::fitsTheDataOnFirstShow()
{
    MapView view;
    view.resize(400, 300);
    view.setResult(twoCells());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    // The cells cover x [1000, 1050) and y [1950, 2050): 50 x 100 m in 360 x 260 px (20 px margin):
    // height limits, 100 / 260 m/px, centred on (1025, 2000).
    QCOMPARE(view.viewport().metresPerPixel(), 100.0 / 260.0);
    QCOMPARE(view.viewport().centre(), QPointF(1025, 2000));
}

void TestMapView::wheelZoomKeepsTheCursorPoint_data()
{
    QTest::addColumn<QPointF>("cursor");
    QTest::addColumn<int>("angle");
    QTest::addColumn<double>("expectedMpp");
    // One notch (120) zooms by 1.25: 2 / 1.25 = 1.6; back one notch: 2 * 1.25 = 2.5.
    QTest::newRow("in at centre") << QPointF(200, 150) << 120 << 1.6;
    QTest::newRow("in at corner") << QPointF(5, 7) << 120 << 1.6;
    QTest::newRow("out at the right") << QPointF(390, 150) << -120 << 2.5;
    // Two notches: 1.25^2 = 1.5625 -> 2 / 1.5625 = 1.28.
    QTest::newRow("two notches") << QPointF(123, 45) << 240 << 1.28;
}

void TestMapView::wheelZoomKeepsTheCursorPoint()
{
    QFETCH(QPointF, cursor);
    QFETCH(int, angle);
    QFETCH(double, expectedMpp);
    const QPointF before = m_view->viewport().screenToWorld(cursor);
    QSignalSpy changed(m_view, &MapView::viewportChanged);
    sendWheel(m_view, cursor, angle);
    QCOMPARE(changed.count(), 1);
    QVERIFY(qFuzzyCompare(m_view->viewport().metresPerPixel(), expectedMpp));
    const QPointF after = m_view->viewport().screenToWorld(cursor);
    QVERIFY(std::abs(after.x() - before.x()) < 1e-6 && std::abs(after.y() - before.y()) < 1e-6);
}

void TestMapView::dragPans()
{
    QTest::mousePress(m_view, Qt::LeftButton, {}, QPoint(100, 100));
    QVERIFY(m_view->isInteracting());
    QTest::mouseMove(m_view, QPoint(130, 90));
    QTest::mouseRelease(m_view, Qt::LeftButton, {}, QPoint(150, 80));
    QVERIFY(!m_view->isInteracting());
    // Total drag (+50, -20) px at 2 m/px: the centre moves 100 m west and 40 m south.
    QCOMPARE(m_view->viewport().centre(), QPointF(900, 1960));
    QCOMPARE(m_view->viewport().metresPerPixel(), 2.0);
}

void TestMapView::keysPanAndZoom_data()
{
    QTest::addColumn<int>("key");
    QTest::addColumn<QPointF>("centre");
    QTest::addColumn<double>("mpp");
    // Arrow keys move the view 80 px (160 m) in the arrow's direction; +/- zoom by 1.5 at the centre.
    QTest::newRow("left") << int(Qt::Key_Left) << QPointF(840, 2000) << 2.0;
    QTest::newRow("right") << int(Qt::Key_Right) << QPointF(1160, 2000) << 2.0;
    QTest::newRow("up") << int(Qt::Key_Up) << QPointF(1000, 2160) << 2.0;
    QTest::newRow("down") << int(Qt::Key_Down) << QPointF(1000, 1840) << 2.0;
    QTest::newRow("plus") << int(Qt::Key_Plus) << QPointF(1000, 2000) << 2.0 / 1.5;
    QTest::newRow("minus") << int(Qt::Key_Minus) << QPointF(1000, 2000) << 3.0;
}

void TestMapView::keysPanAndZoom()
{
    QFETCH(int, key);
    QFETCH(QPointF, centre);
    QFETCH(double, mpp);
    QTest::keyClick(m_view, static_cast<Qt::Key>(key));
    QCOMPARE(m_view->viewport().centre(), centre);
    QCOMPARE(m_view->viewport().metresPerPixel(), mpp);
}

void TestMapView::cacheRendersOnlyOnChange()
{
    m_view->repaint();
    const int base = m_view->renderCount();
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base); // nothing changed
    m_view->setInteracting(true);
    m_view->panByPixels(QPointF(15, 5));
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base); // dragging shifts the cached image
    m_view->setInteracting(false);
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base + 1); // the drag ended: render once at the new centre
    // A zoom first shows the cached image scaled, then renders once it has settled.
    m_view->zoomIn();
    QVERIFY(m_view->isZoomSettling());
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base + 1);
    QTRY_VERIFY_WITH_TIMEOUT(!m_view->isZoomSettling(), 5000);
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base + 2);
    MapStyle style = m_view->mapStyle();
    style.logScale = true;
    m_view->setMapStyle(style);
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base + 3);
}

void TestMapView::paintsTheHeatMapThroughTheCache()
{
    MapStyle style = m_view->mapStyle();
    style.layer(MapLayer::HeatMap).opacity = 1.0;
    style.showLegend = style.showNorthArrow = style.showScaleBar = false;
    m_view->setMapStyle(style);
    // At 2 m/px, centre (1000, 2000) at pixel (200, 150): cell 0 is x [200, 225), y [125, 150);
    // cell 1 is x [200, 225), y [150, 175).
    const QImage image = m_view->grab().toImage();
    const double dpr = image.devicePixelRatio();
    // HiDPI: the cache and the grab follow the screen's ratio (2 in the TestMapViewHiDpi run).
    QCOMPARE(dpr, m_view->devicePixelRatioF());
    if (qEnvironmentVariableIsSet("QT_SCALE_FACTOR"))
        QCOMPARE(dpr, qEnvironmentVariable("QT_SCALE_FACTOR").toDouble());
    QCOMPARE(image.size(), m_view->size() * dpr);
    QCOMPARE(image.pixelColor(QPoint(212, 137) * dpr), QColor(253, 231, 37));
    QCOMPARE(image.pixelColor(QPoint(212, 162) * dpr), QColor(68, 1, 84));
    QCOMPARE(image.pixelColor(QPoint(100, 100) * dpr), MapRenderer::backgroundColour());
    // While a drag is in progress the shifted cache shows the same colours where the cells went.
    m_view->setInteracting(true);
    m_view->panByPixels(QPointF(-100, 0));
    const QImage shifted = m_view->grab().toImage();
    QCOMPARE(shifted.pixelColor(QPoint(112, 137) * dpr), QColor(253, 231, 37));
    QCOMPARE(shifted.pixelColor(QPoint(212, 137) * dpr), MapRenderer::backgroundColour());
}

void TestMapView::backgroundRenderReplacesTheCacheWhenReady()
{
    MapStyle style = m_view->mapStyle();
    style.layer(MapLayer::HeatMap).opacity = 1.0;
    style.showLegend = style.showNorthArrow = style.showScaleBar = false;
    m_view->setMapStyle(style);
    m_view->repaint(); // synchronous: the cache shows cell 0 at pixels x [200, 225), y [125, 150)
    const int base = m_view->renderCount();
    m_view->setBackgroundRendering(true);
    QSignalSpy finished(m_view, &MapView::renderFinished);
    // Pan 100 px left: the paint shows the old image shifted at once and starts a render of the
    // new view on a worker thread, which replaces the cache when it is done.
    m_view->panByPixels(QPointF(-100, 0));
    m_view->repaint();
    QCOMPARE(m_view->renderCount(), base); // nothing rendered on the GUI thread
    QVERIFY(m_view->isRendering() || !finished.isEmpty());
    const double dpr = m_view->devicePixelRatioF();
    const QImage shifted = m_view->grab().toImage();
    QCOMPARE(shifted.pixelColor(QPoint(112, 137) * dpr), QColor(253, 231, 37));
    if (finished.isEmpty())
        QVERIFY(finished.wait(10000));
    QVERIFY(!m_view->isRendering());
    QCOMPARE(m_view->renderCount(), base + 1);
    // The new cache is of the new view: the cell sits 100 px left and its old place is background.
    const QImage rendered = m_view->grab().toImage();
    QCOMPARE(rendered.pixelColor(QPoint(112, 137) * dpr), QColor(253, 231, 37));
    QCOMPARE(rendered.pixelColor(QPoint(112, 162) * dpr), QColor(68, 1, 84));
    QCOMPARE(rendered.pixelColor(QPoint(212, 137) * dpr), MapRenderer::backgroundColour());
    // Nothing changed since: painting again starts no render.
    m_view->repaint();
    QVERIFY(!m_view->isRendering());
    QCOMPARE(m_view->renderCount(), base + 1);
    // A style change while a render runs makes that render stale: exactly one more follows it.
    finished.clear();
    style.logScale = true;
    m_view->setMapStyle(style);
    m_view->repaint();
    QVERIFY(m_view->isRendering()); // until its finished signal is handled
    style.layer(MapLayer::HeatMap).opacity = 0.9;
    m_view->setMapStyle(style);
    m_view->repaint();
    while (finished.size() < 2)
        QVERIFY(finished.wait(10000));
    QVERIFY(!m_view->isRendering());
    QCOMPARE(m_view->renderCount(), base + 3);
    QVERIFY(!finished.wait(300)); // and then no more
}

void TestMapView::activeToolGetsTheEvents()
{
    RecordingTool tool(m_view);
    m_view->setTool(&tool);
    QCOMPARE(m_view->tool(), &tool);
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(250, 100));
    // (250, 100) px: x = 1000 + 50*2 = 1100, y = 2000 - (100 - 150)*2 = 2100.
    QCOMPARE(tool.clicks.size(), size_t(1));
    QCOMPARE(tool.clicks[0], QPointF(1100, 2100));
    QCOMPARE(m_view->viewport().centre(), QPointF(1000, 2000)); // no pan
    sendWheel(m_view, QPointF(10, 10), 120);
    QCOMPARE(tool.wheels, 1);
    QCOMPARE(m_view->viewport().metresPerPixel(), 2.0); // the tool took the wheel
    // Keys the tool ignores still reach the view.
    QTest::keyClick(m_view, Qt::Key_Minus);
    QCOMPARE(m_view->viewport().metresPerPixel(), 3.0);
    m_view->setTool(nullptr);
    QCOMPARE(m_view->tool(), static_cast<MapTool *>(m_view->panTool()));
}

void TestMapView::reportsTheCursorPosition()
{
    QSignalSpy moved(m_view, &MapView::cursorMoved);
    QTest::mouseMove(m_view, QPoint(300, 50));
    QVERIFY(moved.count() >= 1);
    // (300, 50) px: x = 1000 + 100*2, y = 2000 + 100*2.
    QCOMPARE(moved.last().at(0).toPointF(), QPointF(1200, 2200));
}

void TestMapView::legendFoldsOnAClick()
{
    const QRectF open = m_view->renderer().legendBox(m_view->font(), m_view->size());
    QVERIFY(!open.isEmpty());
    RecordingTool tool(m_view);
    m_view->setTool(&tool);
    QTest::mouseClick(m_view, Qt::LeftButton, {}, open.center().toPoint());
    QVERIFY(m_view->legendCollapsed());
    QVERIFY(tool.clicks.empty()); // the click was the legend's, not the tool's
    const QRectF folded = m_view->renderer().legendBox(m_view->font(), m_view->size());
    QVERIFY(folded.height() < open.height());
    QCOMPARE(folded.bottom(), open.bottom()); // still in the bottom-right corner
    QTest::mouseClick(m_view, Qt::LeftButton, {}, folded.center().toPoint());
    QVERIFY(!m_view->legendCollapsed());
    // A click elsewhere is the tool's.
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(20, 20));
    QCOMPARE(tool.clicks.size(), size_t(1));
    m_view->setTool(nullptr);
}

void TestMapView::legendMovesToTheCornerItIsDroppedIn_data()
{
    QTest::addColumn<QPoint>("drop");
    QTest::addColumn<int>("corner");
    // The view is 400 x 300: the quadrant of the drop point picks the corner.
    QTest::newRow("top left") << QPoint(50, 40) << int(Qt::TopLeftCorner);
    QTest::newRow("top right") << QPoint(350, 40) << int(Qt::TopRightCorner);
    QTest::newRow("bottom left") << QPoint(50, 260) << int(Qt::BottomLeftCorner);
}

void TestMapView::legendMovesToTheCornerItIsDroppedIn()
{
    QFETCH(QPoint, drop);
    QFETCH(int, corner);
    const QRectF box = m_view->renderer().legendBox(m_view->font(), m_view->size());
    const MapViewport before = m_view->viewport();
    QTest::mousePress(m_view, Qt::LeftButton, {}, box.center().toPoint());
    QTest::mouseMove(m_view, drop);
    QTest::mouseRelease(m_view, Qt::LeftButton, {}, drop);
    QCOMPARE(int(m_view->renderer().legendCorner()), corner);
    QVERIFY(!m_view->legendCollapsed()); // a drag is no click
    QCOMPARE(m_view->viewport(), before); // nor a pan
    const QRectF moved = m_view->renderer().legendBox(m_view->font(), m_view->size());
    QVERIFY(moved.contains(QPointF(corner == Qt::TopLeftCorner || corner == Qt::BottomLeftCorner ? 20 : 380,
                                   corner == Qt::TopLeftCorner ? 20 : corner == Qt::TopRightCorner ? 80 : 300 - 50)));
}

void TestMapView::zoomLeavesTheLegendRoom()
{
    // A wide view: the data (50 x 100 m) fit beside the legend at the same scale, so they are
    // centred in the part left of it and the legend covers none of them.
    MapView view;
    view.resize(900, 300);
    view.setResult(twoCells());
    view.show();
    QVERIFY(QTest::qWaitForWindowExposed(&view));
    view.zoomToExtent();
    const QRectF legend = view.renderer().legendBox(view.font(), view.size());
    QVERIFY(!legend.isEmpty());
    const QRectF data = view.viewport().worldToScreen(QRectF(QPointF(1000, 1950), QPointF(1050, 2050)));
    QCOMPARE(view.viewport().metresPerPixel(), 100.0 / 260.0); // the height still limits the scale
    QVERIFY2(data.right() < legend.left(), qPrintable(QStringLiteral("%1 vs %2").arg(data.right()).arg(legend.left())));
    const double partWidth = int(legend.left()) - 8;
    QVERIFY(std::abs(data.center().x() - partWidth / 2.0) < 1e-6);
}

QTEST_MAIN(TestMapView)
#include "TestMapView.moc"
