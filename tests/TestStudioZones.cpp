#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include "MapView.h"
#include "VertexEditTool.h"
#include "ZoneDrawTool.h"
#include "studio/MainWindow.h"
#include "studio/ZoneListModel.h"

#include <QAbstractItemModelTester>
#include <QAction>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QUndoStack>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

class TestStudioZones : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); } // QSettings in a test location
    void init();
    void cleanup();
    void drawnZoneUndoRedo();
    void drawnZoneIsKeptInLonLat();
    void movedVertexUndoRestoresExactly();
    void renameAndDeleteUndo();
    void drawnZoneSurvivesSaveAndOpen();
    void shortcuts();
    void importedZoneIsUndoable();

private:
    // Pixel of the map nearest to a world point, and the world point that pixel really shows.
    QPoint pixelOf(QPointF world) const;
    std::vector<QPoint> drawSquare();

    BuildLog *m_log = nullptr;
    QTemporaryDir *m_dir = nullptr;
    MainWindow *m_window = nullptr;
    QAbstractItemModelTester *m_tester = nullptr;
};

void TestStudioZones::init()
{
    m_log = new BuildLog;
    m_dir = new QTemporaryDir;
    m_window = newTestWindow(fakeBuilder(m_log, QThread::currentThread()));
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    // Every model change below is checked by the model tester as it happens.
    m_tester = new QAbstractItemModelTester(m_window->session()->zoneModel(), QAbstractItemModelTester::FailureReportingMode::QtTest);
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    // 0.5 m/px around the fake grid.
    m_window->mapView()->setViewport(MapViewport(QPointF(500050, 3700025), 0.5, m_window->mapView()->size()));
}

void TestStudioZones::cleanup()
{
    delete m_tester;
    delete m_window;
    delete m_dir;
    delete m_log;
}

QPoint TestStudioZones::pixelOf(QPointF world) const
{
    return m_window->mapView()->viewport().worldToScreen(world).toPoint();
}

std::vector<QPoint> TestStudioZones::drawSquare()
{
    m_window->findChild<QAction *>(QStringLiteral("actionDrawZone"))->trigger();
    MapView *map = m_window->mapView();
    if (map->tool() != m_window->zoneDrawTool())
        return {};
    std::vector<QPoint> pixels;
    for (QPointF w : {QPointF(500000, 3700000), QPointF(500040, 3700000), QPointF(500040, 3700040), QPointF(500000, 3700040)}) {
        pixels.push_back(pixelOf(w));
        QTest::mouseClick(map, Qt::LeftButton, {}, pixels.back());
    }
    QTest::keyClick(map, Qt::Key_Return);
    return pixels;
}

void TestStudioZones::drawnZoneUndoRedo()
{
    ZoneListModel *zones = m_window->session()->zoneModel();
    QCOMPARE(zones->rowCount(), 1); // the project's zone, with the outline the build gave it
    QCOMPARE(zones->entry(0).ring, fakeResult(50).zone.rings[0]);
    const std::vector<QPoint> pixels = drawSquare();
    QCOMPARE(pixels.size(), size_t(4));
    std::vector<QPointF> expected;
    for (QPoint p : pixels)
        expected.push_back(m_window->mapView()->viewport().screenToWorld(p));
    QCOMPARE(zones->rowCount(), 2);
    QCOMPARE(zones->entry(1).zone.name, QStringLiteral("Zone 2"));
    QCOMPARE(zones->entry(1).ring, expected);
    QCOMPARE(m_window->session()->project().zones.size(), size_t(2));
    QCOMPARE(m_window->session()->project().selectedZone, 1);
    QCOMPARE(m_window->mapView()->renderer().zones().size(), size_t(2));
    QCOMPARE(m_window->session()->undoStack()->undoText(), QStringLiteral("Add zone “Zone 2”"));

    m_window->findChild<QAction *>(QStringLiteral("actionUndo"))->trigger();
    QCOMPARE(zones->rowCount(), 1);
    QCOMPARE(m_window->session()->project().zones.size(), size_t(1));
    QCOMPARE(m_window->mapView()->renderer().zones().size(), size_t(1));
    m_window->findChild<QAction *>(QStringLiteral("actionRedo"))->trigger();
    QCOMPARE(zones->rowCount(), 2);
    QCOMPARE(zones->entry(1).ring, expected);
}

void TestStudioZones::drawnZoneIsKeptInLonLat()
{
    // Put easting 500000 exactly under a pixel, then start the zone there: in EPSG:32612 that is
    // the central meridian, so the WKT's first longitude is -111.
    MapView *map = m_window->mapView();
    const QPoint p(map->width() / 2, map->height() / 2);
    const MapViewport v = map->viewport();
    map->setViewport(v.withCentre(v.centre() + QPointF(500000.0 - v.screenToWorld(p).x(), 0)));
    m_window->findChild<QAction *>(QStringLiteral("actionDrawZone"))->trigger();
    QTest::mouseClick(map, Qt::LeftButton, {}, p);
    QTest::mouseClick(map, Qt::LeftButton, {}, p + QPoint(60, 0));
    QTest::mouseClick(map, Qt::LeftButton, {}, p + QPoint(30, -50));
    QTest::keyClick(map, Qt::Key_Enter);
    QCOMPARE(m_window->session()->zoneModel()->rowCount(), 2);
    const QString wkt = m_window->session()->zoneModel()->entry(1).zone.source.wkt;
    const QRegularExpression re(QStringLiteral("^POLYGON \\(\\((\\S+) (\\S+), .*, (\\S+) (\\S+)\\)\\)$"));
    const auto m = re.match(wkt);
    QVERIFY2(m.hasMatch(), qPrintable(wkt));
    QVERIFY2(std::abs(m.captured(1).toDouble() + 111.0) < 1e-9, qPrintable(wkt));
    const double lat = m.captured(2).toDouble();
    QVERIFY2(lat > 33.0 && lat < 34.0, qPrintable(wkt)); // northing 3.7e6 m in zone 12 is about 33.4°N
    // Closed ring: the last point repeats the first.
    QCOMPARE(m.captured(3), m.captured(1));
    QCOMPARE(m.captured(4), m.captured(2));
}

void TestStudioZones::movedVertexUndoRestoresExactly()
{
    ZoneListModel *zones = m_window->session()->zoneModel();
    const ZoneEntry original = zones->entry(0);
    m_window->session()->selectZone(0);
    m_window->findChild<QAction *>(QStringLiteral("actionEditVertices"))->trigger();
    MapView *map = m_window->mapView();
    QCOMPARE(map->tool(), static_cast<MapTool *>(m_window->vertexEditTool()));
    // Drag vertex 0 (499990, 3699990) 20 px to the left and 10 px down.
    const QPoint from = pixelOf(original.ring[0]);
    QTest::mousePress(map, Qt::LeftButton, {}, from);
    QTest::mouseMove(map, from + QPoint(-10, 5));
    QTest::mouseRelease(map, Qt::LeftButton, {}, from + QPoint(-20, 10));
    const QPointF dropped = map->viewport().screenToWorld(from + QPoint(-20, 10));
    QCOMPARE(zones->entry(0).ring[0], dropped);
    QCOMPARE(zones->entry(0).ring[1], original.ring[1]);
    QVERIFY(!zones->entry(0).zone.source.wkt.isEmpty()); // an edited file zone is kept as WKT
    QCOMPARE(m_window->session()->undoStack()->undoText(), QStringLiteral("Move vertex 1"));
    m_window->session()->undoStack()->undo();
    QVERIFY(zones->entry(0) == original); // exact coordinates and the file source again
    m_window->session()->undoStack()->redo();
    QCOMPARE(zones->entry(0).ring[0], dropped);
}

void TestStudioZones::renameAndDeleteUndo()
{
    ZoneListModel *zones = m_window->session()->zoneModel();
    m_window->session()->zoneEditor()->renameZone(0, QStringLiteral("  Centre  "));
    QCOMPARE(zones->entry(0).zone.name, QStringLiteral("Centre"));
    QCOMPARE(zones->data(zones->index(0)).toString(), QStringLiteral("Centre"));
    QCOMPARE(m_window->session()->project().zones[0].name, QStringLiteral("Centre"));
    m_window->session()->zoneEditor()->deleteZone(0);
    QCOMPARE(zones->rowCount(), 0);
    QVERIFY(m_window->session()->project().zones.empty());
    m_window->session()->undoStack()->undo();
    QCOMPARE(zones->rowCount(), 1);
    QCOMPARE(zones->entry(0).zone.name, QStringLiteral("Centre"));
    m_window->session()->undoStack()->undo();
    QCOMPARE(zones->entry(0).zone.name, QStringLiteral("Z"));
    QVERIFY(!m_window->session()->undoStack()->canUndo());
}

void TestStudioZones::drawnZoneSurvivesSaveAndOpen()
{
    drawSquare();
    QCOMPARE(m_window->session()->zoneModel()->rowCount(), 2);
    const QString wkt = m_window->session()->zoneModel()->entry(1).zone.source.wkt;
    const QString path = m_dir->filePath(QStringLiteral("saved.patrolproj"));
    QVERIFY(m_window->session()->saveProject(path));
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(path));
    QCOMPARE(m_window->session()->zoneModel()->rowCount(), 2);
    QCOMPARE(m_window->session()->zoneModel()->entry(1).zone.source.wkt, wkt);
    QCOMPARE(m_window->session()->project().selectedZone, 1);
    QVERIFY(!m_window->session()->undoStack()->canUndo()); // a fresh history for the opened project
    QVERIFY(shown.wait(5000));                   // the selected (drawn) zone is built
}

void TestStudioZones::shortcuts()
{
    const auto shortcut = [this](const char *name) { return m_window->findChild<QAction *>(QLatin1String(name))->shortcuts(); };
    QVERIFY(shortcut("actionUndo").contains(QKeySequence(QKeySequence::Undo)));
    QVERIFY(shortcut("actionRedo").contains(QKeySequence(QStringLiteral("Ctrl+Shift+Z"))));
    QVERIFY(shortcut("actionDrawZone").contains(QKeySequence(QStringLiteral("Ctrl+D"))));
    QVERIFY(shortcut("actionBuildGrid").contains(QKeySequence(QStringLiteral("Ctrl+B"))));
    QVERIFY(shortcut("actionOpenProject").contains(QKeySequence(QKeySequence::Open)));
    QVERIFY(shortcut("actionSaveProject").contains(QKeySequence(QKeySequence::Save)));
    // The map tools are exclusive: drawing unchecks pan.
    m_window->findChild<QAction *>(QStringLiteral("actionDrawZone"))->trigger();
    QVERIFY(!m_window->findChild<QAction *>(QStringLiteral("actionPan"))->isChecked());
    QVERIFY(m_window->findChild<QAction *>(QStringLiteral("actionDrawZone"))->isChecked());
}

void TestStudioZones::importedZoneIsUndoable()
{
    const QString file = TestPaths::resources(u"/samples/mesa/zone.geojson");
    m_window->session()->zoneEditor()->importZone(file, QStringLiteral("zone"), QStringLiteral("1"));
    ZoneListModel *zones = m_window->session()->zoneModel();
    QCOMPARE(zones->rowCount(), 2);
    QCOMPARE(zones->entry(1).zone.name, QStringLiteral("1"));
    QCOMPARE(zones->entry(1).zone.source.path, QFileInfo(file).absoluteFilePath());
    QCOMPARE(zones->entry(1).zone.source.attribute, QStringLiteral("zone"));
    QVERIFY(zones->entry(1).ring.empty()); // known once built
    QCOMPARE(m_window->session()->project().selectedZone, 1);
    // The grid request of the selected zone names the file and the feature.
    QCOMPARE(m_window->session()->project().gridRequest().zone.value, QStringLiteral("1"));
    m_window->session()->undoStack()->undo();
    QCOMPARE(zones->rowCount(), 1);
    QSignalSpy errors(m_window, &MainWindow::errorReported);
    m_window->session()->zoneEditor()->importZone(m_dir->filePath(QStringLiteral("nothing.geojson")));
    QCOMPARE(errors.count(), 1);
    QCOMPARE(zones->rowCount(), 1);
}

QTEST_MAIN(TestStudioZones)
#include "TestStudioZones.moc"
