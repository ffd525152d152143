#include "MapView.h"
#include "PolygonCheck.h"
#include "VertexEditTool.h"
#include "ZoneDrawTool.h"

#include <QImage>
#include <QSignalSpy>
#include <QTest>

using namespace patrol;

// The view: 400 x 300 px, centre (1000, 2000) at 2 m/px, so pixel (px, py) is the world point
// (1000 + (px - 200) * 2, 2000 - (py - 150) * 2).
class TestMapZoneTools : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void init();
    void cleanup();
    void segmentsIntersect_data();
    void segmentsIntersect();
    void selfIntersection_data();
    void selfIntersection();
    void clicksAndEnterDrawAPolygon();
    void doubleClickFinishes();
    void refusesACrossingVertex();
    void refusesACrossingClose();
    void backspaceAndEscape();
    void hintAndRefusalMark();
    void dragMovesAVertex();
    void refusesAMoveThatCrosses();
    void doubleClickOnAnEdgeInsertsAVertex();

private:
    MapView *m_view = nullptr;
    ZoneDrawTool *m_draw = nullptr;
    std::vector<std::vector<QPointF>> m_finished;
    QStringList m_rejected;
};

void TestMapZoneTools::init()
{
    m_view = new MapView;
    m_view->resize(400, 300);
    m_view->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_view));
    m_view->setViewport(MapViewport(QPointF(1000, 2000), 2.0, QSize(400, 300)));
    m_draw = new ZoneDrawTool(m_view);
    m_view->setTool(m_draw);
    m_finished.clear();
    m_rejected.clear();
    connect(m_draw, &ZoneDrawTool::polygonFinished, this, [this](const std::vector<QPointF> &ring) { m_finished.push_back(ring); });
    connect(m_draw, &ZoneDrawTool::vertexRejected, this, [this](const QString &message) { m_rejected << message; });
}

void TestMapZoneTools::cleanup()
{
    delete m_view;
    m_view = nullptr;
}

void TestMapZoneTools::segmentsIntersect_data()
{
    QTest::addColumn<QLineF>("ab");
    QTest::addColumn<QLineF>("cd");
    QTest::addColumn<bool>("expected");
    QTest::newRow("cross") << QLineF(0, 0, 2, 2) << QLineF(0, 2, 2, 0) << true;
    QTest::newRow("touch at an end") << QLineF(0, 0, 2, 0) << QLineF(2, 0, 3, 5) << true;
    QTest::newRow("T junction") << QLineF(0, 0, 4, 0) << QLineF(2, 0, 2, 3) << true;
    QTest::newRow("collinear overlap") << QLineF(0, 0, 4, 0) << QLineF(3, 0, 6, 0) << true;
    QTest::newRow("collinear apart") << QLineF(0, 0, 1, 0) << QLineF(2, 0, 3, 0) << false;
    QTest::newRow("parallel") << QLineF(0, 0, 4, 0) << QLineF(0, 1, 4, 1) << false;
    QTest::newRow("would cross if longer") << QLineF(0, 0, 1, 1) << QLineF(0, 4, 4, 0) << false;
}

void TestMapZoneTools::segmentsIntersect()
{
    QFETCH(QLineF, ab);
    QFETCH(QLineF, cd);
    QFETCH(bool, expected);
    QCOMPARE(PolygonCheck::segmentsIntersect(ab.p1(), ab.p2(), cd.p1(), cd.p2()), expected);
    QCOMPARE(PolygonCheck::segmentsIntersect(cd.p1(), cd.p2(), ab.p1(), ab.p2()), expected);
}

void TestMapZoneTools::selfIntersection_data()
{
    QTest::addColumn<QPolygonF>("ring");
    QTest::addColumn<int>("vertex"); // -1: simple
    QTest::newRow("square") << QPolygonF({{0, 0}, {4, 0}, {4, 4}, {0, 4}}) << -1;
    QTest::newRow("concave") << QPolygonF({{0, 0}, {4, 0}, {2, 1}, {4, 4}, {0, 4}}) << -1;
    // Bow tie 0-1-2-3: edge 2->3 ((4,0) -> (0,4)) crosses edge 0->1 ((0,0) -> (4,4)).
    QTest::newRow("bow tie") << QPolygonF({{0, 0}, {4, 4}, {4, 0}, {0, 4}}) << 2;
    QTest::newRow("triangle") << QPolygonF({{0, 0}, {4, 0}, {0, 4}}) << -1;
}

void TestMapZoneTools::selfIntersection()
{
    QFETCH(QPolygonF, ring);
    QFETCH(int, vertex);
    const auto bad = PolygonCheck::firstSelfIntersection(std::vector<QPointF>(ring.begin(), ring.end()));
    QCOMPARE(bad.value_or(-1), vertex);
}

void TestMapZoneTools::clicksAndEnterDrawAPolygon()
{
    for (QPoint p : {QPoint(100, 100), QPoint(300, 100), QPoint(300, 200), QPoint(100, 200)})
        QTest::mouseClick(m_view, Qt::LeftButton, {}, p);
    QCOMPARE(m_draw->vertices().size(), size_t(4));
    QTest::keyClick(m_view, Qt::Key_Return);
    QCOMPARE(m_finished.size(), size_t(1));
    // (100,100) -> (800, 2100); (300,100) -> (1200, 2100); (300,200) -> (1200, 1900); (100,200) -> (800, 1900).
    const std::vector<QPointF> expected{{800, 2100}, {1200, 2100}, {1200, 1900}, {800, 1900}};
    QCOMPARE(m_finished[0], expected);
    QVERIFY(m_draw->vertices().empty()); // ready for the next zone
    QVERIFY(m_rejected.isEmpty());
}

void TestMapZoneTools::doubleClickFinishes()
{
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(100, 100));
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(300, 100));
    // As a user's double click arrives: a click, then the double-click event at the same place.
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(200, 250));
    QTest::mouseDClick(m_view, Qt::LeftButton, {}, QPoint(200, 250));
    QVERIFY2(m_rejected.isEmpty(), qPrintable(m_rejected.join(QLatin1Char('\n'))));
    QCOMPARE(m_finished.size(), size_t(1));
    // The double-click's first press placed the last vertex: (200, 250) -> (1000, 1800).
    const std::vector<QPointF> expected{{800, 2100}, {1200, 2100}, {1000, 1800}};
    QCOMPARE(m_finished[0], expected);
    // A double-click event alone (no click before it) also places its vertex before finishing.
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(100, 100));
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(300, 100));
    QTest::mouseDClick(m_view, Qt::LeftButton, {}, QPoint(200, 250));
    QCOMPARE(m_finished.size(), size_t(2));
    QCOMPARE(m_finished[1], expected);
}

void TestMapZoneTools::refusesACrossingVertex()
{
    for (QPoint p : {QPoint(100, 100), QPoint(300, 100), QPoint(300, 200)})
        QTest::mouseClick(m_view, Qt::LeftButton, {}, p);
    // From (300,200) to (200,50) the edge crosses the first edge (y = 100 between x 100 and 300) at
    // x = 233.3: vertex 4 is refused and names edge 1-2.
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(200, 50));
    QCOMPARE(m_draw->vertices().size(), size_t(3));
    QCOMPARE(m_rejected.size(), 1);
    QVERIFY2(m_rejected[0].contains(QStringLiteral("Vertex 4")) && m_rejected[0].contains(QStringLiteral("edge 1–2")), qPrintable(m_rejected[0]));
}

void TestMapZoneTools::refusesACrossingClose()
{
    // 0 (100,100), 1 (300,100), 2 (100,200), 3 (300,200): closing 3 -> 0 crosses edge 2 (1 -> 2).
    for (QPoint p : {QPoint(100, 100), QPoint(300, 100), QPoint(100, 200), QPoint(300, 200)})
        QTest::mouseClick(m_view, Qt::LeftButton, {}, p);
    QCOMPARE(m_draw->vertices().size(), size_t(4));
    QTest::keyClick(m_view, Qt::Key_Enter);
    QVERIFY(m_finished.empty());
    QCOMPARE(m_rejected.size(), 1);
    QVERIFY2(m_rejected[0].contains(QStringLiteral("vertex 4")) && m_rejected[0].contains(QStringLiteral("edge 2–3")), qPrintable(m_rejected[0]));
    // Backspace the offending vertex and close as a triangle.
    QTest::keyClick(m_view, Qt::Key_Backspace);
    QTest::keyClick(m_view, Qt::Key_Enter);
    QCOMPARE(m_finished.size(), size_t(1));
    QCOMPARE(m_finished[0].size(), size_t(3));
}

void TestMapZoneTools::backspaceAndEscape()
{
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(100, 100));
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(300, 100));
    QTest::keyClick(m_view, Qt::Key_Backspace);
    QCOMPARE(m_draw->vertices(), (std::vector<QPointF>{{800, 2100}}));
    QTest::keyClick(m_view, Qt::Key_Enter); // one vertex: refused
    QCOMPARE(m_rejected.size(), 1);
    QTest::keyClick(m_view, Qt::Key_Escape);
    QVERIFY(m_draw->vertices().empty());
    QVERIFY(m_finished.empty());
    // Keys the tool does not use still reach the view: + zooms in.
    QTest::keyClick(m_view, Qt::Key_Plus);
    QCOMPARE(m_view->viewport().metresPerPixel(), 2.0 / 1.5);
}

void TestMapZoneTools::hintAndRefusalMark()
{
    QSignalSpy hints(m_draw, &ZoneDrawTool::hintChanged);
    QVERIFY(m_draw->hintText().contains(QStringLiteral("first corner")));
    // The hint is drawn on the map: a light box at the top, inside the view.
    const QRectF box = m_draw->hintRect(m_view->size());
    QVERIFY(!box.isEmpty() && QRectF(m_view->rect()).contains(box));
    QImage image = m_view->grab().toImage();
    const QColor inside = image.pixelColor(box.toAlignedRect().adjusted(3, 3, -3, -3).topLeft());
    QVERIFY2(inside.lightness() > 200, qPrintable(inside.name()));

    for (QPoint p : {QPoint(100, 100), QPoint(300, 100), QPoint(300, 200)})
        QTest::mouseClick(m_view, Qt::LeftButton, {}, p);
    QCOMPARE(hints.count(), 3);
    QVERIFY(hints.last().first().toString().contains(QStringLiteral("corner 4")));
    QVERIFY(m_draw->hintText().contains(QStringLiteral("Enter finishes")));
    QVERIFY(!m_draw->rejectedVertex());

    // A crossing vertex (as in refusesACrossingVertex) is marked red where it was clicked:
    // (200, 50) is the world point (1000, 2200).
    QTest::mouseClick(m_view, Qt::LeftButton, {}, QPoint(200, 50));
    QCOMPARE(m_rejected.size(), 1);
    QVERIFY(m_draw->rejectedVertex());
    QCOMPARE(*m_draw->rejectedVertex(), QPointF(1000, 2200));
    image = m_view->grab().toImage();
    int red = 0;
    for (int y = 40; y <= 60; ++y)
        for (int x = 190; x <= 210; ++x) {
            const QColor c = image.pixelColor(x, y);
            red += c.red() > 150 && c.green() < 90 && c.blue() < 90 ? 1 : 0;
        }
    QVERIFY2(red >= 10, qPrintable(QString::number(red)));

    // The first Esc dismisses the refusal (the mark goes, the hint comes back, the outline stays);
    // the second drops the outline.
    const int before = hints.count();
    QTest::keyClick(m_view, Qt::Key_Escape);
    QVERIFY(!m_draw->rejectedVertex());
    QCOMPARE(m_draw->vertices().size(), size_t(3));
    QCOMPARE(hints.count(), before + 1);
    QCOMPARE(hints.last().first().toString(), m_draw->hintText());
    QTest::keyClick(m_view, Qt::Key_Escape);
    QVERIFY(m_draw->vertices().empty());

    // Another tool: no hint, and an empty one for the status bar.
    MapTool other(m_view);
    m_view->setTool(&other);
    QVERIFY(hints.last().first().toString().isEmpty());
    QVERIFY(m_draw->hintRect(m_view->size()).isEmpty());
    m_view->setTool(m_draw);
}

static ZonePolygon squareZone()
{
    // Screen square (100,100)-(300,200).
    ZonePolygon z;
    z.rings = {{{800, 2100}, {1200, 2100}, {1200, 1900}, {800, 1900}}};
    return z;
}

void TestMapZoneTools::dragMovesAVertex()
{
    m_view->setZones({squareZone()});
    m_view->setSelectedZone(0);
    VertexEditTool edit(m_view);
    m_view->setTool(&edit);
    std::vector<QPointF> moved;
    int movedVertex = -1;
    connect(&edit, &VertexEditTool::vertexMoved, this, [&](int zone, int vertex, const std::vector<QPointF> &ring) {
        QCOMPARE(zone, 0);
        movedVertex = vertex;
        moved = ring;
    });
    // Grab vertex 0 from 3 px away (within the 8 px radius) and drop it at (120, 90).
    QTest::mousePress(m_view, Qt::LeftButton, {}, QPoint(103, 102));
    QTest::mouseMove(m_view, QPoint(110, 95));
    QTest::mouseRelease(m_view, Qt::LeftButton, {}, QPoint(120, 90));
    QCOMPARE(movedVertex, 0);
    // (120, 90) -> (1000 - 160, 2000 + 120) = (840, 2120); the others stay.
    const std::vector<QPointF> expected{{840, 2120}, {1200, 2100}, {1200, 1900}, {800, 1900}};
    QCOMPARE(moved, expected);
    QCOMPARE(m_view->viewport().centre(), QPointF(1000, 2000)); // no pan
}

void TestMapZoneTools::refusesAMoveThatCrosses()
{
    m_view->setZones({squareZone()});
    m_view->setSelectedZone(0);
    VertexEditTool edit(m_view);
    m_view->setTool(&edit);
    int moves = 0;
    QString message;
    connect(&edit, &VertexEditTool::vertexMoved, this, [&] { ++moves; });
    connect(&edit, &VertexEditTool::editRejected, this, [&](const QString &m) { message = m; });
    // Vertex 1 (100,100) dragged to (350,150): the closing edge (100,200) -> (350,150) crosses the
    // edge x = 300 (vertices 2-3) at y = 160, so the ring would cross itself.
    QTest::mousePress(m_view, Qt::LeftButton, {}, QPoint(100, 100));
    QTest::mouseRelease(m_view, Qt::LeftButton, {}, QPoint(350, 150));
    QCOMPARE(moves, 0);
    QVERIFY2(message.contains(QStringLiteral("vertex 1")), qPrintable(message));
}

void TestMapZoneTools::doubleClickOnAnEdgeInsertsAVertex()
{
    m_view->setZones({squareZone()});
    m_view->setSelectedZone(0);
    VertexEditTool edit(m_view);
    m_view->setTool(&edit);
    std::vector<QPointF> inserted;
    int at = -1;
    connect(&edit, &VertexEditTool::vertexInserted, this, [&](int, int vertex, const std::vector<QPointF> &ring) {
        at = vertex;
        inserted = ring;
    });
    // 4 px below the middle of the top edge: the closest edge point is (200, 100) -> (1000, 2100).
    QTest::mouseDClick(m_view, Qt::LeftButton, {}, QPoint(200, 104));
    QCOMPARE(at, 1);
    const std::vector<QPointF> expected{{800, 2100}, {1000, 2100}, {1200, 2100}, {1200, 1900}, {800, 1900}};
    QCOMPARE(inserted, expected);
}

QTEST_MAIN(TestMapZoneTools)
#include "TestMapZoneTools.moc"
