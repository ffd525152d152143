// A refused streets or crimes file leaves the project exactly as it was: the sources, the modified
// flag, the grid on the map, and the next Build Grid. On the real Mesa sample and the real builder,
// with the sample's own files opened in the wrong role.
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include "MapView.h"
#include "studio/MainWindow.h"

#include <QSignalSpy>
#include <QStandardPaths>
#include <QTemporaryDir>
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
    void mixedLayerWithLinesIsTaken();

private:
    // A GeoJSON FeatureCollection of these WKT-like geometries (GeoJSON "geometry" objects) in
    // EPSG:4326 around Mesa: GDAL declares such a mixed layer "Unknown".
    QString writeGeoJson(const QString &name, const QStringList &geometries);
    QTemporaryDir m_dir;
};

QString TestStudioRefusedSource::writeGeoJson(const QString &name, const QStringList &geometries)
{
    QStringList features;
    for (const QString &g : geometries)
        features << QStringLiteral(R"({"type": "Feature", "properties": {}, "geometry": %1})").arg(g);
    const QString path = m_dir.filePath(name);
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly))
        return {};
    f.write(QStringLiteral(R"({"type": "FeatureCollection", "features": [%1]})").arg(features.join(QStringLiteral(", "))).toUtf8());
    return path;
}

namespace {
const QString kPoint = QStringLiteral(R"({"type": "Point", "coordinates": [-111.83, 33.41]})");
const QString kPolygon = QStringLiteral(R"({"type": "Polygon", "coordinates": [[[-111.84, 33.40], [-111.82, 33.40], [-111.82, 33.42], [-111.84, 33.40]]]})");
const QString kLine = QStringLiteral(R"({"type": "LineString", "coordinates": [[-111.84, 33.41], [-111.82, 33.41]]})");
}

void TestStudioRefusedSource::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
}

void TestStudioRefusedSource::refusedFileLeavesTheProject_data()
{
    QTest::addColumn<bool>("asStreets");
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("fragments"); // the error names the file and what to do instead
    const QString crimes = QFileInfo(TestPaths::sampleData(u"/mesa/crimes.shp")).absoluteFilePath();
    const QString streets = QFileInfo(TestPaths::sampleData(u"/mesa/streets.shp")).absoluteFilePath();
    const QString zone = QFileInfo(TestPaths::resources(u"/samples/mesa/zone.geojson")).absoluteFilePath();
    QTest::newRow("points as streets") << true << crimes
                                       << QStringList{crimes, QStringLiteral("holds points"), QStringLiteral("File > Open Crimes")};
    QTest::newRow("lines as crimes") << false << streets
                                     << QStringList{streets, QStringLiteral("holds lines"), QStringLiteral("File > Open Streets")};
    QTest::newRow("polygons as streets") << true << zone
                                         << QStringList{zone, QStringLiteral("holds polygons"), QStringLiteral("Zone > Import Zones")};
    // Not a map file at all: the shapefile's .prj (text GDAL reads with no vector driver).
    const QString prj = QFileInfo(TestPaths::sampleData(u"/mesa/streets.prj")).absoluteFilePath();
    const QString mixed = writeGeoJson(QStringLiteral("points-and-polygons.geojson"), {kPoint, kPolygon});
    QTest::newRow("mixed, no lines, as streets") << true << mixed << QStringList{mixed, QStringLiteral("holds no street lines")};
    const QString noPoints = writeGeoJson(QStringLiteral("lines-and-polygons.geojson"), {kLine, kPolygon});
    QTest::newRow("mixed, no points, as crimes") << false << noPoints << QStringList{noPoints, QStringLiteral("holds no crime points")};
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
    QVERIFY(session->openProject(TestPaths::resources(u"/samples/mesa/mesa.patrolproj")));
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

void TestStudioRefusedSource::mixedLayerWithLinesIsTaken()
{
    // A mixed layer is taken when it has features of the wanted kind: the builder reads those.
    BuildLog log;
    StudioSession session(fakeBuilder(&log, QThread::currentThread()), fakeBuilder(&log, QThread::currentThread()));
    DataImporter importer(&session, nullptr, false);
    QSignalSpy errors(&session, &StudioSession::errorReported);
    const QString streets = writeGeoJson(QStringLiteral("lines-and-points.geojson"), {kPoint, kLine});
    QVERIFY(importer.openStreets(streets));
    QCOMPARE(session.project().streets.path, streets);
    QVERIFY(importer.openCrimes(CrimeSource{streets, {}, {}, {}, {}, {}, {}}));
    QCOMPARE(session.project().crimes.path, streets);
    QCOMPARE(errors.count(), 0);
    QVERIFY(session.isModified());
}

QTEST_MAIN(TestStudioRefusedSource)
#include "TestStudioRefusedSource.moc"
