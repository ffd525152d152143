#include "MapView.h"
#include "ZoneSelectTool.h"
#include "grid/GeoData.h"

#include <QSignalSpy>
#include <QTest>

using namespace patrol;

// The view: 400 x 300 px, centre (1000, 2000) at 2 m/px, so world (x, y) is the pixel
// (200 + (x - 1000) / 2, 150 - (y - 2000) / 2). Zones:
//   0 "big":    world (800..1200, 1900..2100)  -> pixels (100..300, 100..200)
//   1 "inner":  world (950..1050, 1950..2050)  -> pixels (175..225, 125..175), inside zone 0
//   2 "far":    world (1300..1380, 2150..2200) -> pixels (350..390, 50..75), with a hole
//               world (1330..1350, 2165..2185) -> pixels (365..375, 57.5..67.5)
class TestMapZoneSelect : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init();
    void cleanup();
    void clickSelects_data();
    void clickSelects();
    void dragPansWithoutSelecting();
    void deleteKeyAsksToDeleteTheSelectedZone();

private:
    static ZonePolygon box(double x0, double y0, double x1, double y1)
    {
        ZonePolygon z;
        z.rings = {{{x0, y1}, {x1, y1}, {x1, y0}, {x0, y0}}};
        return z;
    }
    MapView *m_view = nullptr;
    ZoneSelectTool *m_tool = nullptr;
};

void TestMapZoneSelect::init()
{
    m_view = new MapView;
    m_view->resize(400, 300);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
    m_view->setViewport(MapViewport(QPointF(1000, 2000), 2.0, QSize(400, 300)));
    ZonePolygon far = box(1300, 2150, 1380, 2200);
    far.rings.push_back(box(1330, 2165, 1350, 2185).rings[0]);
    m_view->setZones({box(800, 1900, 1200, 2100), box(950, 1950, 1050, 2050), far});
    m_tool = new ZoneSelectTool(m_view);
    m_view->setTool(m_tool);
}

void TestMapZoneSelect::cleanup()
{
    delete m_view;
    m_view = nullptr;
}

void TestMapZoneSelect::clickSelects_data()
{
    QTest::addColumn<QPoint>("pixel");
    QTest::addColumn<int>("zone"); // -1: no zone, no signal
    QTest::newRow("inside the big zone only") << QPoint(120, 110) << 0;
    QTest::newRow("inside both: the smaller wins") << QPoint(200, 150) << 1;
    QTest::newRow("3 px outside the big zone's edge") << QPoint(97, 150) << 0;
    QTest::newRow("10 px outside every zone") << QPoint(90, 150) << -1;
    QTest::newRow("inside the far zone") << QPoint(355, 70) << 2;
    QTest::newRow("in the far zone's hole, 4.5 px from its ring") << QPoint(370, 62) << 2;
    QTest::newRow("empty map corner") << QPoint(20, 280) << -1;
}

void TestMapZoneSelect::clickSelects()
{
    QFETCH(QPoint, pixel);
    QFETCH(int, zone);
    QCOMPARE(m_tool->zoneAt(pixel), zone);
    QSignalSpy clicked(m_tool, &ZoneSelectTool::zoneClicked);
    QTest::mouseClick(m_view, Qt::LeftButton, {}, pixel);
    QCOMPARE(clicked.size(), zone >= 0 ? 1 : 0);
    if (zone >= 0)
        QCOMPARE(clicked.at(0).at(0).toInt(), zone);
    QCOMPARE(m_view->viewport().centre(), QPointF(1000, 2000));
}

void TestMapZoneSelect::dragPansWithoutSelecting()
{
    QSignalSpy clicked(m_tool, &ZoneSelectTool::zoneClicked);
    QTest::mousePress(m_view, Qt::LeftButton, {}, QPoint(120, 110));
    QTest::mouseMove(m_view, QPoint(140, 110));
    QTest::mouseRelease(m_view, Qt::LeftButton, {}, QPoint(160, 120));
    QCOMPARE(clicked.size(), 0);
    // Dragged 40 px right and 10 px down at 2 m/px: the centre moves 80 m west and 20 m north.
    QCOMPARE(m_view->viewport().centre(), QPointF(920, 2020));
}

void TestMapZoneSelect::deleteKeyAsksToDeleteTheSelectedZone()
{
    QSignalSpy remove(m_tool, &ZoneSelectTool::deleteRequested);
    m_view->setSelectedZone(-1);
    QTest::keyClick(m_view, Qt::Key_Delete);
    QCOMPARE(remove.size(), 0); // nothing selected
    m_view->setSelectedZone(2);
    QTest::keyClick(m_view, Qt::Key_Delete);
    QTest::keyClick(m_view, Qt::Key_Backspace);
    QCOMPARE(remove.size(), 2);
    QCOMPARE(remove.at(0).at(0).toInt(), 2);
    QCOMPARE(remove.at(1).at(0).toInt(), 2);
}

QTEST_MAIN(TestMapZoneSelect)
#include "TestMapZoneSelect.moc"
