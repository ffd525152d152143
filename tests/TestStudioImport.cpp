// Data import in the studio: File > Open streets / crimes, the layer chooser's listing, files
// dropped on the map, on the real Mesa sample (and a two-layer GeoPackage written from it).
#include "TestStudioFixtures.h"
#include "TestPaths.h"

#include "MapView.h"
#include "grid/VectorLayerInfo.h"
#include "studio/MainWindow.h"
#include "studio/OpenLayerDialog.h"
#include "studio/ZoneListModel.h"

#include <QAction>
#include <QApplication>
#include <QMimeData>
#include <QSignalSpy>
#include <QStandardPaths>
#include <QTest>
#include <QTreeWidget>
#include <QUndoStack>
#include <QUrl>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <mutex>

using namespace patrol;
using namespace patrol::studio;
using namespace patrol::studio::testing;

namespace {

// The requests the studio sent to the grid builder (the fake result comes back).
struct RequestLog
{
    std::mutex mutex;
    std::vector<GridRequest> requests;
    GridRequest last()
    {
        std::lock_guard lock(mutex);
        return requests.empty() ? GridRequest{} : requests.back();
    }
    size_t count()
    {
        std::lock_guard lock(mutex);
        return requests.size();
    }
};

} // namespace

class TestStudioImport : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void listsLayers_data();
    void listsLayers();
    void layerDialogPreselectsTheWantedKind();
    void openStreetsAndCrimesRebuild();
    void openActionsHaveShortcuts();
    void multiLayerFileTakesTheLayerOfTheRightKind();
    void droppedFilesGoByGeometry();
    void droppedCsvBecomesTheCrimes();
    void badFilesAreReported();
    void init();
    void cleanup();

private:
    bool waitForRequests(size_t n) { return QTest::qWaitFor([&] { return m_log->count() >= n && !m_window->session()->buildTask()->isRunning(); }, 10000); }

    QTemporaryDir m_data;
    QString m_gpkg;
    QString m_zones;
    RequestLog *m_log = nullptr;
    QTemporaryDir *m_dir = nullptr;
    MainWindow *m_window = nullptr;
};

void TestStudioImport::initTestCase()
{
    QStandardPaths::setTestModeEnabled(true);
    GDALAllRegister();
    QVERIFY(m_data.isValid());
    // streets + crimes in one GeoPackage, copied from the Mesa shapefiles.
    m_gpkg = m_data.filePath(QStringLiteral("mesa.gpkg"));
    GDALDriver *gpkg = GetGDALDriverManager()->GetDriverByName("GPKG");
    QVERIFY(gpkg);
    {
        GDALDatasetUniquePtr out(gpkg->Create(m_gpkg.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
        QVERIFY(out);
        for (const char *name : {"streets", "crimes"}) {
            const QByteArray src = TestPaths::sampleData(u"/mesa/").toUtf8() + name + ".shp";
            GDALDatasetUniquePtr in(GDALDataset::Open(src.constData(), GDAL_OF_VECTOR));
            QVERIFY(in);
            QVERIFY(out->CopyLayer(in->GetLayer(0), name));
        }
    }
    // A polygon layer: a square of 200 ft around the first Mesa crime, in the crimes' CRS.
    m_zones = m_data.filePath(QStringLiteral("zones.gpkg"));
    {
        GDALDatasetUniquePtr in(GDALDataset::Open(TestPaths::sampleData(u"/mesa/crimes.shp").toUtf8().constData(), GDAL_OF_VECTOR));
        QVERIFY(in);
        OGRLayer *crimes = in->GetLayer(0);
        crimes->ResetReading();
        OGRFeatureUniquePtr first(crimes->GetNextFeature());
        const OGRPoint *p = first->GetGeometryRef()->toPoint();
        GDALDatasetUniquePtr out(gpkg->Create(m_zones.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
        OGRLayer *layer = out->CreateLayer("zones", crimes->GetSpatialRef(), wkbPolygon, nullptr);
        QVERIFY(layer);
        OGRLinearRing ring;
        ring.addPoint(p->getX() - 100, p->getY() - 100);
        ring.addPoint(p->getX() + 100, p->getY() - 100);
        ring.addPoint(p->getX() + 100, p->getY() + 100);
        ring.addPoint(p->getX() - 100, p->getY() + 100);
        ring.closeRings();
        OGRPolygon polygon;
        polygon.addRing(&ring);
        OGRFeature f(layer->GetLayerDefn());
        f.SetGeometry(&polygon);
        QCOMPARE(layer->CreateFeature(&f), OGRERR_NONE);
    }
}

void TestStudioImport::init()
{
    m_log = new RequestLog;
    m_dir = new QTemporaryDir;
    StudioOptions options;
    RequestLog *log = m_log;
    options.builder = [log](const GridRequest &request, Feedback *) {
        {
            std::lock_guard lock(log->mutex);
            log->requests.push_back(request);
        }
        return fakeResult(request.parameters.cellSize);
    };
    options.showDialogs = false;
    options.restoreWindowState = false;
    m_window = new MainWindow(options);
    m_window->resize(1000, 700);
    m_window->show();
    QVERIFY(QTest::qWaitForWindowExposed(m_window));
    // The fixture project has one zone, so every change of the sources rebuilds the grid.
    QVERIFY(m_window->session()->openProject(writeProject(*m_dir)));
    QVERIFY(waitForRequests(1));
}

void TestStudioImport::cleanup()
{
    delete m_window;
    m_window = nullptr;
    delete m_dir;
    delete m_log;
}

void TestStudioImport::listsLayers_data()
{
    QTest::addColumn<QString>("file");
    QTest::addColumn<QStringList>("names");
    QTest::addColumn<QList<int>>("kinds");
    QTest::addColumn<QList<qlonglong>>("counts");
    const int line = int(VectorLayerInfo::Kind::Line);
    const int point = int(VectorLayerInfo::Kind::Point);
    // expected.md: 293 street lines, 287 crime points.
    QTest::newRow("streets.shp") << TestPaths::sampleData(u"/mesa/streets.shp") << QStringList{QStringLiteral("streets")}
                                 << QList<int>{line} << QList<qlonglong>{293};
    QTest::newRow("crimes.shp") << TestPaths::sampleData(u"/mesa/crimes.shp") << QStringList{QStringLiteral("crimes")}
                                << QList<int>{point} << QList<qlonglong>{287};
    QTest::newRow("two-layer gpkg") << QString() << QStringList{QStringLiteral("streets"), QStringLiteral("crimes")}
                                    << QList<int>{line, point} << QList<qlonglong>{293, 287};
}

void TestStudioImport::listsLayers()
{
    QFETCH(QString, file);
    QFETCH(QStringList, names);
    QFETCH(QList<int>, kinds);
    QFETCH(QList<qlonglong>, counts);
    const std::vector<VectorLayerInfo> layers = VectorLayerInfo::list(file.isEmpty() ? m_gpkg : file);
    QCOMPARE(int(layers.size()), names.size());
    for (size_t i = 0; i < layers.size(); ++i) {
        QCOMPARE(layers[i].name, names[i]);
        QCOMPARE(int(layers[i].kind), kinds[i]);
        QCOMPARE(layers[i].featureCount, counts[i]);
        // The .prj's NAD_1983_StatePlane_Arizona_Central_FIPS_0202_Feet, identified by GDAL in both formats.
        QCOMPARE(layers[i].crs, QStringLiteral("ESRI:102649"));
    }
    QCOMPARE(VectorLayerInfo::firstOfKind(layers, VectorLayerInfo::Kind::Polygon), -1);
}

void TestStudioImport::layerDialogPreselectsTheWantedKind()
{
    const std::vector<VectorLayerInfo> layers = VectorLayerInfo::list(m_gpkg);
    OpenLayerDialog forCrimes(m_gpkg, layers, VectorLayerInfo::Kind::Point);
    QCOMPARE(forCrimes.layerList()->topLevelItemCount(), 2);
    QCOMPARE(forCrimes.selectedLayer(), QStringLiteral("crimes"));
    QCOMPARE(forCrimes.layerList()->topLevelItem(0)->text(2), QLocale().toString(293));
    OpenLayerDialog forStreets(m_gpkg, layers, VectorLayerInfo::Kind::Line);
    QCOMPARE(forStreets.selectedLayer(), QStringLiteral("streets"));
    forStreets.layerList()->setCurrentItem(forStreets.layerList()->topLevelItem(1));
    QCOMPARE(forStreets.selectedLayer(), QStringLiteral("crimes"));
}

void TestStudioImport::openStreetsAndCrimesRebuild()
{
    const QString streets = TestPaths::sampleData(u"/mesa/streets.shp");
    const QString crimes = TestPaths::sampleData(u"/mesa/crimes.shp");
    QVERIFY(m_window->importer()->openStreets(streets));
    QVERIFY(waitForRequests(2));
    QCOMPARE(m_log->last().streets.path, QFileInfo(streets).absoluteFilePath());
    QCOMPARE(m_log->last().streets.layer, QStringLiteral("streets"));
    QVERIFY(m_window->session()->isModified());
    QVERIFY(m_window->importer()->openCrimes(CrimeSource{crimes, {}, {}, {}, {}, {}, {}}));
    QVERIFY(waitForRequests(3));
    QCOMPARE(m_log->last().crimes.path, QFileInfo(crimes).absoluteFilePath());
    QCOMPARE(m_log->last().streets.path, QFileInfo(streets).absoluteFilePath());
    QCOMPARE(m_window->session()->project().crimes.path, QFileInfo(crimes).absoluteFilePath());
    // Saved with the project, relative to its file.
    const QString saved = m_dir->filePath(QStringLiteral("saved.patrolproj"));
    QVERIFY(m_window->session()->saveProject(saved));
    QCOMPARE(StudioProject::load(saved).streets.path, QFileInfo(streets).absoluteFilePath());
}

void TestStudioImport::openActionsHaveShortcuts()
{
    auto *streets = m_window->findChild<QAction *>(QStringLiteral("actionOpenStreets"));
    auto *crimes = m_window->findChild<QAction *>(QStringLiteral("actionOpenCrimes"));
    QVERIFY(streets && crimes);
    QCOMPARE(streets->shortcut(), QKeySequence(QStringLiteral("Ctrl+Alt+S")));
    QCOMPARE(crimes->shortcut(), QKeySequence(QStringLiteral("Ctrl+Alt+C")));
    // Not taken by any other action of the window.
    for (QAction *a : m_window->findChildren<QAction *>())
        if (a != streets && a != crimes && !a->shortcut().isEmpty()) {
            QVERIFY2(a->shortcut() != streets->shortcut(), qPrintable(a->objectName()));
            QVERIFY2(a->shortcut() != crimes->shortcut(), qPrintable(a->objectName()));
        }
}

void TestStudioImport::multiLayerFileTakesTheLayerOfTheRightKind()
{
    QVERIFY(m_window->importer()->openStreets(m_gpkg));
    QVERIFY(m_window->importer()->openCrimes(CrimeSource{m_gpkg, {}, {}, {}, {}, {}, {}}));
    QVERIFY(waitForRequests(3));
    const GridRequest r = m_log->last();
    QCOMPARE(r.streets.path, m_gpkg);
    QCOMPARE(r.streets.layer, QStringLiteral("streets"));
    QCOMPARE(r.crimes.path, m_gpkg);
    QCOMPARE(r.crimes.layer, QStringLiteral("crimes"));
    // An explicit layer is read as given, and refused when it holds the other geometry.
    QVERIFY(m_window->importer()->openCrimes(CrimeSource{m_gpkg, QStringLiteral("crimes"), {}, {}, {}, {}, {}}));
    QCOMPARE(m_window->session()->project().crimes.layer, QStringLiteral("crimes"));
    QSignalSpy errors(m_window, &MainWindow::errorReported);
    QVERIFY(!m_window->importer()->openStreets(m_gpkg, QStringLiteral("crimes")));
    QCOMPARE(errors.count(), 1);
    QCOMPARE(m_window->session()->project().streets.layer, QStringLiteral("streets"));
}

void TestStudioImport::droppedFilesGoByGeometry()
{
    const int zonesBefore = m_window->session()->zoneModel()->rowCount();
    // A real drop event on the map: streets.shp (lines), crimes.shp (points), zones.gpkg (polygons).
    auto *mime = new QMimeData;
    mime->setUrls({QUrl::fromLocalFile(TestPaths::sampleData(u"/mesa/streets.shp")),
                   QUrl::fromLocalFile(TestPaths::sampleData(u"/mesa/crimes.shp")), QUrl::fromLocalFile(m_zones)});
    MapView *map = m_window->mapView();
    QDropEvent drop(QPointF(map->width() / 2.0, map->height() / 2.0), Qt::CopyAction, mime, Qt::LeftButton, Qt::NoModifier);
    QSignalSpy dropped(map, &MapView::filesDropped);
    static_cast<QObject *>(map)->event(&drop); // as the drag manager delivers it
    delete mime;
    QCOMPARE(dropped.count(), 1);
    QCOMPARE(m_window->session()->project().streets.path, QFileInfo(TestPaths::sampleData(u"/mesa/streets.shp")).absoluteFilePath());
    QCOMPARE(m_window->session()->project().crimes.path, QFileInfo(TestPaths::sampleData(u"/mesa/crimes.shp")).absoluteFilePath());
    QCOMPARE(m_window->session()->zoneModel()->rowCount(), zonesBefore + 1);
    QCOMPARE(m_window->session()->project().zones.back().source.path, m_zones);
    QCOMPARE(m_window->session()->project().zones.back().name, QStringLiteral("zones"));
    // The zone import is undoable like any other.
    m_window->session()->undoStack()->undo();
    QCOMPARE(m_window->session()->zoneModel()->rowCount(), zonesBefore);

    // From the two-layer file, the drop takes its first line layer as the streets.
    QCOMPARE(m_window->importer()->openDroppedFiles({m_gpkg}), 1);
    QCOMPARE(m_window->session()->project().streets.path, m_gpkg);
    QCOMPARE(m_window->session()->project().streets.layer, QStringLiteral("streets"));
}

void TestStudioImport::droppedCsvBecomesTheCrimes()
{
    // Without dialogs the CSV import takes the columns and CRS it recognises: lon/lat, WGS 84.
    const QString path = m_dir->filePath(QStringLiteral("points.csv"));
    QFile f(path);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write("id,latitude,longitude,category,date\n1,33.41,-111.83,theft,2020-01-01\n");
    f.close();
    const size_t before = m_log->count();
    QCOMPARE(m_window->importer()->openDroppedFiles({path}), 1);
    QVERIFY(waitForRequests(before + 1));
    const CrimeSource c = m_log->last().crimes;
    QCOMPARE(c.path, path);
    QCOMPARE(c.xColumn, QStringLiteral("longitude"));
    QCOMPARE(c.yColumn, QStringLiteral("latitude"));
    QCOMPARE(c.crs, QStringLiteral("EPSG:4326"));
    QCOMPARE(c.typeField, QStringLiteral("category"));
    QCOMPARE(c.dateField, QStringLiteral("date"));
}

void TestStudioImport::badFilesAreReported()
{
    QSignalSpy errors(m_window, &MainWindow::errorReported);
    const StreetSource before = m_window->session()->project().streets;
    QVERIFY(!m_window->importer()->openStreets(m_dir->filePath(QStringLiteral("missing.shp"))));
    const QString junk = m_dir->filePath(QStringLiteral("junk.geojson"));
    {
        QFile f(junk);
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write("this is not geojson");
    }
    QCOMPARE(m_window->importer()->openDroppedFiles({junk}), 0);
    QVERIFY(!m_window->importer()->openCrimes(CrimeSource{junk, {}, {}, {}, {}, {}, {}}));
    QCOMPARE(errors.count(), 3);
    QVERIFY2(errors.at(1).at(0).toString().contains(junk), qPrintable(errors.at(1).at(0).toString()));
    QCOMPARE(m_window->session()->project().streets.path, before.path);
}

QTEST_MAIN(TestStudioImport)
#include "TestStudioImport.moc"
