#include "TestStudioFixtures.h"
#include "studio/CrimeFilterPanel.h"
#include "studio/LayersDock.h"
#include "MapView.h"
#include "PatrolError.h"
#include "grid/PointTransformer.h"
#include "studio/MainWindow.h"
#include "studio/ScenarioDock.h"
#include "studio/StatisticsDock.h"
#include "studio/ZoneListModel.h"

#include <QAction>
#include <QCheckBox>
#include <QSlider>
#include <QDoubleSpinBox>
#include <QFile>
#include <QFileInfo>
#include <QImage>
#include <QListWidget>
#include <QSignalSpy>
#include <QTemporaryDir>
#include <QStandardItemModel>
#include <QStandardPaths>
#include <QUndoStack>
#include <QTest>
#include <QThread>

#include <atomic>
#include <chrono>
#include <thread>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;


class TestStudioWindow : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); } // QSettings in a test location
    void init();
    void cleanup();
    void opensAProjectAndShowsTheGrid();
    void corruptProjectChangesNothing();
    void scenarioDockDrivesTheBuild();
    void cancelStopsTheBuild();
    void layersDockChangesTheMap();
    void cursorShowsWorkingCrsAndLonLat();
    void exportsPngAndSvg();
    void saveAsThenReopen();
    void newProjectStartsEmpty();
    void exportsTheGrid();
    void missingFilesAreReportedAndTheRestOpens();

private:
    BuildLog *m_log = nullptr;
    MainWindow *m_window = nullptr;
    QTemporaryDir *m_dir = nullptr;
};

void TestStudioWindow::init()
{
    m_log = new BuildLog;
    m_dir = new QTemporaryDir;
    m_window = newTestWindow(fakeBuilder(m_log, QThread::currentThread()));
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
}

void TestStudioWindow::cleanup()
{
    delete m_window;
    delete m_dir;
    delete m_log;
}

void TestStudioWindow::opensAProjectAndShowsTheGrid()
{
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QCOMPARE(m_window->session()->project().name, QStringLiteral("Fake city"));
    QVERIFY(shown.wait(5000));
    QCOMPARE(m_log->calls.load(), 1);
    QVERIFY(m_log->offGuiThread.load());
    QVERIFY(m_window->session()->result());
    QCOMPARE(m_window->mapView()->renderer().result()->cells.size(), 2);
    QCOMPARE(m_window->statisticsText(), QStringLiteral("M 2 · zone nodes 2 · aux 0 · edges 1 · 0.01 km² · crimes kept 2, dropped 0"));
    const auto rows = m_window->statisticsDock()->rows();
    QVERIFY(rows.contains(qMakePair(QStringLiteral("Nodes (M)"), QStringLiteral("2"))));
    QVERIFY(rows.contains(qMakePair(QStringLiteral("Working CRS"), QStringLiteral("EPSG:32612"))));
    // The map zoomed to the zone: its 120 x 70 m box is fully visible.
    QVERIFY(m_window->mapView()->viewport().visibleWorldRect().contains(QRectF(499990, 3699990, 120, 70)));
}

void TestStudioWindow::corruptProjectChangesNothing()
{
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    const QString before = m_window->session()->projectPath();
    const QString bad = m_dir->filePath(QStringLiteral("bad.patrolproj"));
    QFile f(bad);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("{ not json");
    f.close();
    QSignalSpy errors(m_window, &MainWindow::errorReported);
    QVERIFY(!m_window->session()->openProject(bad));
    QCOMPARE(errors.count(), 1);
    QVERIFY(errors.at(0).at(0).toString().contains(QStringLiteral("not valid JSON")));
    QCOMPARE(m_window->session()->projectPath(), before);
    QCOMPARE(m_window->session()->project().name, QStringLiteral("Fake city"));
    QVERIFY(m_window->session()->result());
    QCOMPARE(m_log->calls.load(), 1);
}

void TestStudioWindow::scenarioDockDrivesTheBuild()
{
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    QCOMPARE(m_window->scenarioDock()->cellSizeBox()->value(), 50.0);
    m_window->scenarioDock()->cellSizeBox()->setValue(25.0);
    QCOMPARE(m_window->session()->project().scenario.cellSize, 25.0);
    m_window->findChild<QAction *>(QStringLiteral("actionBuildGrid"))->trigger();
    QVERIFY(shown.wait(5000));
    QCOMPARE(m_log->calls.load(), 2);
    QCOMPARE(m_log->cellSize.load(), 25.0);
    QCOMPARE(m_window->session()->result()->cellSize, 25.0);
}

void TestStudioWindow::cancelStopsTheBuild()
{
    m_log->waitForCancel = true;
    QSignalSpy canceled(m_window->session()->buildTask(), &GridBuildTask::canceled);
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(m_window->session()->buildTask()->isRunning());
    QAction *cancel = m_window->findChild<QAction *>(QStringLiteral("actionCancelBuild"));
    QVERIFY(cancel->isEnabled());
    cancel->trigger();
    QVERIFY(canceled.wait(5000));
    QVERIFY(!m_window->session()->buildTask()->isRunning());
    QVERIFY(!cancel->isEnabled());
    QCOMPARE(shown.count(), 0);
    QVERIFY(!m_window->session()->result());
}

void TestStudioWindow::layersDockChangesTheMap()
{
    QListWidget *list = m_window->layersDock()->layerList();
    QListWidgetItem *streets = list->item(LayersDock::rowOf(MapLayer::Streets));
    QVERIFY(m_window->mapView()->mapStyle().layer(MapLayer::Streets).visible);
    streets->setCheckState(Qt::Unchecked);
    QVERIFY(!m_window->mapView()->mapStyle().layer(MapLayer::Streets).visible);
    QVERIFY(!m_window->session()->project().style.layer(MapLayer::Streets).visible);
    list->setCurrentRow(LayersDock::rowOf(MapLayer::HeatMap));
    m_window->layersDock()->opacitySlider()->setValue(40);
    QCOMPARE(m_window->mapView()->mapStyle().layer(MapLayer::HeatMap).opacity, 0.4);
}

void TestStudioWindow::cursorShowsWorkingCrsAndLonLat()
{
    // The transformer on its own: UTM 12N easting 500000 lies on the zone's central meridian, -111°;
    // northing 0 is the equator.
    const PointTransformer t(32612, 4326);
    const QPointF ll = t.transform(QPointF(500000, 0)).value();
    QVERIFY(std::abs(ll.x() + 111.0) < 1e-9 && std::abs(ll.y()) < 1e-9);

    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    MapView *map = m_window->mapView();
    const QPoint pixel(map->width() / 2, map->height() / 2);
    // Put easting 500000 exactly under that pixel.
    const MapViewport v = map->viewport();
    const QPointF under = v.screenToWorld(pixel);
    map->setViewport(v.withCentre(v.centre() + QPointF(500000.0 - under.x(), 0)));
    QTest::mouseMove(map, pixel);
    const QString text = m_window->cursorText();
    QVERIFY2(text.startsWith(QStringLiteral("E 500000.0  N ")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("111.000000°W")), qPrintable(text));
    QVERIFY2(text.contains(QStringLiteral("°N")), qPrintable(text));
}

void TestStudioWindow::exportsPngAndSvg()
{
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    const QString png = m_dir->filePath(QStringLiteral("map.png"));
    QVERIFY(m_window->exportMap(png));
    const QImage image(png);
    QCOMPARE(image.size(), m_window->mapView()->size() * 2);
    const QString svg = m_dir->filePath(QStringLiteral("map.svg"));
    QVERIFY(m_window->exportMap(svg));
    QFile f(svg);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.contains("<svg"));
    QVERIFY(text.contains("Fake city")); // the title
}

void TestStudioWindow::saveAsThenReopen()
{
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    m_window->scenarioDock()->snapBox()->setValue(0.0);
    m_window->layersDock()->logScaleBox()->setChecked(true);
    const QString copy = m_dir->filePath(QStringLiteral("copy.patrolproj"));
    QVERIFY(m_window->session()->saveProject(copy));
    QCOMPARE(m_window->session()->projectPath(), copy);
    const StudioProject saved = m_window->session()->project();
    QVERIFY(m_window->session()->openProject(copy));
    QVERIFY(m_window->session()->project() == saved);
    QCOMPARE(m_window->session()->project().scenario.snapDistance, 0.0);
    QVERIFY(m_window->mapView()->mapStyle().logScale);
    QVERIFY(m_window->layersDock()->logScaleBox()->isChecked());
    QVERIFY(shown.wait(5000));
}

void TestStudioWindow::newProjectStartsEmpty()
{
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    m_window->scenarioDock()->snapBox()->setValue(20.0);
    QVERIFY(m_window->session()->isModified());
    const int builds = m_log->calls;
    QSignalSpy opened(m_window->session(), &StudioSession::projectChanged);
    QVERIFY(m_window->newProject()); // no dialogs in tests: unsaved changes are discarded
    QCOMPARE(opened.size(), 1);
    QVERIFY(m_window->session()->project() == StudioProject());
    QVERIFY(m_window->session()->projectPath().isEmpty());
    QVERIFY(!m_window->session()->isModified());
    QVERIFY(!m_window->session()->result());
    QCOMPARE(m_window->session()->zoneModel()->rowCount(), 0);
    QCOMPARE(m_window->session()->undoStack()->count(), 0);
    QCOMPARE(m_window->scenarioDock()->snapBox()->value(), GridParameters().snapDistance);
    QCOMPARE(m_window->scenarioDock()->filterPanel()->typeModel()->rowCount(), 0);
    QVERIFY(m_window->windowTitle().startsWith(QStringLiteral("Untitled")));
    QVERIFY(!shown.wait(300)); // no zone: nothing to build
    QCOMPARE(int(m_log->calls), builds);
}

void TestStudioWindow::exportsTheGrid()
{
    QSignalSpy errors(m_window, &MainWindow::errorReported);
    QVERIFY(!m_window->session()->exportGrid(m_dir->filePath(QStringLiteral("early.jsonl")))); // no grid yet
    QCOMPARE(errors.count(), 1);
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(shown.wait(5000));
    QVERIFY(!m_window->session()->exportGrid(m_dir->filePath(QStringLiteral("grid.shp")))); // not a grid format
    QVERIFY(errors.last().at(0).toString().contains(QStringLiteral(".gpkg, .jsonl, .csv or .json")));
    QSignalSpy exported(m_window->session(), &StudioSession::gridExported);
    const QString jsonl = m_dir->filePath(QStringLiteral("cells.jsonl"));
    QVERIFY(m_window->session()->exportGrid(jsonl));
    QVERIFY(exported.wait(5000));
    QVERIFY(CellTable::readJsonl(jsonl) == fakeResult(50).cells);
    const QString csv = m_dir->filePath(QStringLiteral("stats.csv"));
    QVERIFY(m_window->session()->exportGrid(csv));
    QVERIFY(exported.wait(5000));
    QFile f(csv);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray text = f.readAll();
    QVERIFY(text.startsWith("key,value\n"));
    // The fake statistics: M = 2, one edge, 0.0084 km² (as the shortest round-tripping decimal).
    QVERIFY2(text.contains("\nkept_nodes,2\n"), text.constData());
    QVERIFY2(text.contains("\nedges,1\n"), text.constData());
    QVERIFY2(text.contains("\nzone_area_km2,0.0084\n"), text.constData());
    QVERIFY2(text.contains("\nbox_rows,0 0\n"), text.constData());
    QVERIFY2(text.contains("\nworking_crs,EPSG:32612\n"), text.constData());
    const QString gpkg = m_dir->filePath(QStringLiteral("grid.gpkg"));
    QVERIFY(m_window->session()->exportGrid(gpkg));
    QVERIFY(exported.wait(10000));
    QVERIFY(QFileInfo(gpkg).size() > 0);
}

void TestStudioWindow::missingFilesAreReportedAndTheRestOpens()
{
    // The fake project's streets.shp and crimes.shp do not exist; its zone file does not either.
    QSignalSpy missing(m_window->session(), &StudioSession::missingFile);
    QSignalSpy shown(m_window, &MainWindow::gridShown);
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QCOMPARE(missing.count(), 3);
    QCOMPARE(missing.at(0).at(0).toString(), QStringLiteral("streets"));
    QCOMPARE(missing.at(0).at(1).toString(), m_dir->filePath(QStringLiteral("streets.shp")));
    QCOMPARE(missing.at(1).at(0).toString(), QStringLiteral("crimes"));
    QCOMPARE(missing.at(2).at(0).toString(), QStringLiteral("zone 1"));
    // Everything else opened: the name, the scenario, the zone, and the build goes ahead.
    QCOMPARE(m_window->session()->project().name, QStringLiteral("Fake city"));
    QCOMPARE(m_window->session()->project().zones.size(), size_t(1));
    QVERIFY(shown.wait(5000));
    // With the files present nothing is reported.
    for (const char *name : {"streets.shp", "crimes.shp", "zone.geojson"}) {
        QFile touch(m_dir->filePath(QLatin1String(name)));
        QVERIFY(touch.open(QIODevice::WriteOnly));
    }
    missing.clear();
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QCOMPARE(missing.count(), 0);
}

QTEST_MAIN(TestStudioWindow)
#include "TestStudioWindow.moc"
