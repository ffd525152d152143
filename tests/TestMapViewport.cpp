#include "MapViewport.h"

#include <QTest>

using namespace patrol;

class TestMapViewport : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void worldToScreen_data();
    void worldToScreen();
    void roundTrip_data();
    void roundTrip();
    void zoomKeepsAnchorFixed_data();
    void zoomKeepsAnchorFixed();
    void panFollowsTheMouse();
    void fittingShowsTheWholeRect();
    void zoomIsBounded();
    void scaleDenominator();
};

// Centre (1000, 2000) m, 2 m per pixel, 400 x 300 px: the centre is at pixel (200, 150).
static const MapViewport fixture(QPointF(1000, 2000), 2.0, QSize(400, 300));

void TestMapViewport::worldToScreen_data()
{
    QTest::addColumn<QPointF>("world");
    QTest::addColumn<QPointF>("screen");
    QTest::newRow("centre") << QPointF(1000, 2000) << QPointF(200, 150);
    // 100 m east = 50 px right.
    QTest::newRow("east") << QPointF(1100, 2000) << QPointF(250, 150);
    // 100 m north = 50 px up (north-up, screen y grows down).
    QTest::newRow("north") << QPointF(1000, 2100) << QPointF(200, 100);
    // Top-left corner: x = 1000 - 200*2 = 600, y = 2000 + 150*2 = 2300.
    QTest::newRow("top-left") << QPointF(600, 2300) << QPointF(0, 0);
    QTest::newRow("bottom-right") << QPointF(1400, 1700) << QPointF(400, 300);
}

void TestMapViewport::worldToScreen()
{
    QFETCH(QPointF, world);
    QFETCH(QPointF, screen);
    QCOMPARE(fixture.worldToScreen(world), screen);
    QCOMPARE(fixture.screenToWorld(screen), world);
}

void TestMapViewport::roundTrip_data()
{
    QTest::addColumn<QPointF>("centre");
    QTest::addColumn<double>("mpp");
    QTest::addColumn<QPointF>("world");
    // UTM-sized coordinates must survive the round trip to well under a millimetre.
    QTest::newRow("mesa utm") << QPointF(422000.5, 3697500.25) << 0.37 << QPointF(421877.123, 3697612.987);
    QTest::newRow("far outside") << QPointF(0, 0) << 10.0 << QPointF(-123456.5, 98765.25);
    QTest::newRow("tiny scale") << QPointF(500, 500) << 0.01 << QPointF(500.123, 499.877);
}

void TestMapViewport::roundTrip()
{
    QFETCH(QPointF, centre);
    QFETCH(double, mpp);
    QFETCH(QPointF, world);
    const MapViewport v(centre, mpp, QSize(1024, 768));
    const QPointF back = v.screenToWorld(v.worldToScreen(world));
    QVERIFY2(std::abs(back.x() - world.x()) < 1e-6 && std::abs(back.y() - world.y()) < 1e-6,
             qPrintable(QStringLiteral("%1,%2").arg(back.x(), 0, 'f', 9).arg(back.y(), 0, 'f', 9)));
}

void TestMapViewport::zoomKeepsAnchorFixed_data()
{
    QTest::addColumn<QPointF>("anchor");
    QTest::addColumn<double>("factor");
    QTest::addColumn<double>("expectedMpp");
    QTest::newRow("in at centre") << QPointF(200, 150) << 2.0 << 1.0;
    QTest::newRow("in at corner") << QPointF(0, 0) << 1.25 << 1.6;
    QTest::newRow("out at right edge") << QPointF(399, 10) << 0.5 << 4.0;
    QTest::newRow("in off-centre") << QPointF(37.5, 281.25) << 8.0 << 0.25;
}

void TestMapViewport::zoomKeepsAnchorFixed()
{
    QFETCH(QPointF, anchor);
    QFETCH(double, factor);
    QFETCH(double, expectedMpp);
    const QPointF before = fixture.screenToWorld(anchor);
    const MapViewport zoomed = fixture.zoomedAt(anchor, factor);
    QCOMPARE(zoomed.metresPerPixel(), expectedMpp);
    QCOMPARE(zoomed.size(), fixture.size());
    const QPointF after = zoomed.screenToWorld(anchor);
    QVERIFY(std::abs(after.x() - before.x()) < 1e-9 && std::abs(after.y() - before.y()) < 1e-9);
}

void TestMapViewport::panFollowsTheMouse()
{
    // Dragging 10 px right and 5 px down moves the world with the mouse: the centre goes 20 m west
    // and 10 m north.
    const MapViewport p = fixture.panned(QPointF(10, 5));
    QCOMPARE(p.centre(), QPointF(980, 2010));
    // The world point that was under (100, 100) is now under (110, 105).
    QCOMPARE(p.worldToScreen(fixture.screenToWorld(QPointF(100, 100))), QPointF(110, 105));
}

void TestMapViewport::fittingShowsTheWholeRect()
{
    // 800 x 300 m in a 400 x 300 px view without margin: width limits, 2 m/px; centred.
    const MapViewport v = MapViewport::fitting(QRectF(0, 0, 800, 300), QSize(400, 300), 0.0);
    QCOMPARE(v.metresPerPixel(), 2.0);
    QCOMPARE(v.centre(), QPointF(400, 150));
    // With a 50 px margin: (400 - 100) px for 800 m -> 8/3 m/px; (300 - 100) px for 300 m -> 1.5.
    const MapViewport m = MapViewport::fitting(QRectF(0, 0, 800, 300), QSize(400, 300), 50.0);
    QCOMPARE(m.metresPerPixel(), 800.0 / 300.0);
    const QRectF visible = m.visibleWorldRect();
    QVERIFY(visible.contains(QRectF(0, 0, 800, 300)));
}

void TestMapViewport::zoomIsBounded()
{
    MapViewport v = fixture;
    for (int i = 0; i < 100; ++i)
        v = v.zoomedAt(QPointF(10, 10), 4.0);
    QCOMPARE(v.metresPerPixel(), MapViewport::minMetresPerPixel);
    QVERIFY(fixture.zoomedAt(QPointF(1, 1), 0.0) == fixture);
}

void TestMapViewport::scaleDenominator()
{
    // 2 m per pixel at 96 dpi: one pixel is 0.0254/96 m of screen, so 1 : 2 * 96 / 0.0254 = 7559.05...
    QCOMPARE(qRound(fixture.scaleDenominator(96.0)), 7559);
}

QTEST_GUILESS_MAIN(TestMapViewport)
#include "TestMapViewport.moc"
