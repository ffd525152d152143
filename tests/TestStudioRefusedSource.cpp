// A refused streets or crimes file leaves the project exactly as it was: the sources, the modified
// flag, the grid on the map, and the next Build Grid. On the real Mesa sample and the real builder,
// with the sample's own files opened in the wrong role.
#include "TestStudioFixtures.h"

#include "MapView.h"
#include "studio/MainWindow.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

class TestStudioRefusedSource : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void refusedFileLeavesTheProject_data();
    void refusedFileLeavesTheProject();
};

void TestStudioRefusedSource::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
}

void TestStudioRefusedSource::refusedFileLeavesTheProject_data()
{
    QTest::addColumn<bool>("asStreets");
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("fragments"); // the error names the file and what to do instead
    const QString crimes = QFileInfo(QStringLiteral(PATROL_SAMPLE_DATA "/mesa/crimes.shp")).absoluteFilePath();
    const QString streets = QFileInfo(QStringLiteral(PATROL_SAMPLE_DATA "/mesa/streets.shp")).absoluteFilePath();
    const QString zone = QFileInfo(QStringLiteral(PATROL_RESOURCES "/samples/mesa/zone.geojson")).absoluteFilePath();
    QTest::newRow("points as streets") << true << crimes
                                       << QStringList{crimes, QStringLiteral("holds points"), QStringLiteral("File > Open Crimes")};
    QTest::newRow("lines as crimes") << false << streets
                                     << QStringList{streets, QStringLiteral("holds lines"), QStringLiteral("File > Open Streets")};
    QTest::newRow("polygons as streets") << true << zone
                                         << QStringList{zone, QStringLiteral("holds polygons"), QStringLiteral("Zone > Import Zones")};
    // Not a map file at all: the shapefile's .prj (text GDAL reads with no vector driver).
    const QString prj = QFileInfo(QStringLiteral(PATROL_SAMPLE_DATA "/mesa/streets.prj")).absoluteFilePath();
    QTest::newRow("not a map file as crimes") << false << prj
                                              << QStringList{prj, QStringLiteral("is not a map file that PatrolStudio can read (GDAL: ")};
}

void TestStudioRefusedSource::refusedFileLeavesTheProject()
{
    QFETCH(bool, asStreets);
    QFETCH(QString, file);
    QFETCH(QStringList, fragments);

    StudioOptions options; // the real builder
    options.showDialogs = false;
    options.restoreWindowState = false;
    MainWindow window(options);
    window.resize(1200, 800);
    window.show();
    QVERIFY(QTest::qWaitForWindowExposed(&window));
    StudioSession *session = window.session();
    QSignalSpy grids(session, &StudioSession::gridChanged);
    QVERIFY(session->openProject(QStringLiteral(PATROL_RESOURCES "/samples/mesa/mesa.patrolproj")));
    QVERIFY(grids.wait(60000));
    const std::shared_ptr<const GridBuildResult> built = session->result();
    QVERIFY(built);
    QVERIFY(built->statistics.zoneNodes > 0);
    QVERIFY(QTest::qWaitFor([&] { return window.mapView()->renderer().sharedResult() == built; }, 10000));
    QVERIFY(!session->isModified());
    const StudioProject before = session->project();
    const size_t streetFeatures = built->streets.size();
    const size_t crimePoints = built->crimes.size();
    QCOMPARE(streetFeatures, size_t(293)); // expected.md: 293 street lines, 287 crime points
    QCOMPARE(crimePoints, size_t(287));

    QSignalSpy errors(&window, &MainWindow::errorReported);
    QSignalSpy modified(session, &StudioSession::modifiedChanged);
    grids.clear();
    const bool taken = asStreets ? window.importer()->openStreets(file)
                                 : window.importer()->openCrimes(CrimeSource{file, {}, {}, {}, {}, {}, {}});
    QVERIFY(!taken);
    QCOMPARE(errors.count(), 1);
    const QString message = errors.first().first().toString();
    for (const QString &fragment : fragments)
        QVERIFY2(message.contains(fragment), qPrintable(message));

    // The project as it was: both sources, the modified flag, no build started.
    const StudioProject &after = session->project();
    QCOMPARE(after.streets.path, before.streets.path);
    QCOMPARE(after.streets.layer, before.streets.layer);
    QCOMPARE(after.streets.crs, before.streets.crs);
    QCOMPARE(after.crimes.path, before.crimes.path);
    QCOMPARE(after.crimes.layer, before.crimes.layer);
    QCOMPARE(after.crimes.crs, before.crimes.crs);
    QVERIFY(!session->isModified());
    QCOMPARE(modified.count(), 0);
    QVERIFY(!session->buildTask()->isRunning());
    QCOMPARE(grids.count(), 0);
    // The map still shows the sample's grid, streets and crimes.
    QCOMPARE(session->result(), built);
    QCOMPARE(window.mapView()->renderer().sharedResult(), built);

    // The next Build Grid reads the sample's own files again and builds the same grid.
    session->buildGrid();
    QVERIFY(grids.wait(60000));
    QCOMPARE(errors.count(), 1);
    const std::shared_ptr<const GridBuildResult> rebuilt = session->result();
    QVERIFY(rebuilt && rebuilt != built);
    QCOMPARE(rebuilt->statistics.zoneNodes, built->statistics.zoneNodes);
    QCOMPARE(rebuilt->streets.size(), streetFeatures);
    QCOMPARE(rebuilt->crimes.size(), crimePoints);
}

QTEST_MAIN(TestStudioRefusedSource)
#include "TestStudioRefusedSource.moc"
