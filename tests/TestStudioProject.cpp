#include "PatrolError.h"
#include "StudioProject.h"
#include "TestPaths.h"

#include <QDir>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTest>

using namespace patrol;
using namespace patrol::studio;

class TestStudioProject : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void roundTrip();
    void pathsAreRelativeToTheProjectFile();
    void bundledSampleOpens();
    void rejectsBadFiles_data();
    void rejectsBadFiles();
    void failedSaveKeepsThePreviousFile();
};

static StudioProject sampleProject(const QString &root)
{
    StudioProject p;
    p.name = QStringLiteral("Test city");
    p.streets.path = root + QStringLiteral("/data/streets.gpkg");
    p.streets.layer = QStringLiteral("roads");
    p.crimes.path = root + QStringLiteral("/data/crimes.csv");
    p.crimes.xColumn = QStringLiteral("lon");
    p.crimes.yColumn = QStringLiteral("lat");
    p.crimes.crs = QStringLiteral("EPSG:4326");
    p.crimes.typeField = QStringLiteral("category");
    p.crimes.dateField = QStringLiteral("reported");
    ProjectZone fileZone{QStringLiteral("North"), {}};
    fileZone.source.path = root + QStringLiteral("/zones/zones.geojson");
    fileZone.source.attribute = QStringLiteral("id");
    fileZone.source.value = QStringLiteral("7");
    ProjectZone drawn{QStringLiteral("Drawn"), {}};
    drawn.source.wkt = QStringLiteral("POLYGON ((-111.8 33.4,-111.79 33.4,-111.79 33.41,-111.8 33.4))");
    p.zones = {fileZone, drawn};
    p.selectedZone = 1;
    p.scenario.cellSize = 25.0;
    p.scenario.steps = 30;
    p.scenario.snapDistance = 0.0;
    p.filter.types = QStringList{QStringLiteral("theft"), QStringLiteral("burglary")};
    p.filter.from = QStringLiteral("2020-01-01");
    p.filter.to = QStringLiteral("2020-12-31");
    p.style.logScale = true;
    p.style.layer(MapLayer::Crimes).visible = false;
    p.style.layer(MapLayer::HeatMap).opacity = 0.5;
    p.style.layer(MapLayer::Zones).colour = QColor(10, 200, 30);
    p.runs = QStringList{root + QStringLiteral("/runs/first")};
    p.sweeps = QStringList{root + QStringLiteral("/sweeps/seeds")};
    BackgroundSource photo;
    photo.path = root + QStringLiteral("/data/orthophoto.tif");
    photo.opacity = 0.4;
    BackgroundSource pumps;
    pumps.path = root + QStringLiteral("/data/pumps.gpkg");
    pumps.layer = QStringLiteral("pumps");
    pumps.visible = false;
    pumps.colour = QStringLiteral("#ff8800");
    BackgroundSource tiles;
    tiles.path = QStringLiteral("WMS:https://example.org/wms");
    p.backgrounds = {photo, pumps, tiles};
    return p;
}

void TestStudioProject::roundTrip()
{
    QTemporaryDir dir;
    const StudioProject p = sampleProject(dir.path());
    const QString file = dir.filePath(QStringLiteral("city.patrolproj"));
    p.save(file);
    const StudioProject back = StudioProject::load(file);
    QVERIFY(back == p);
    QCOMPARE(back.zones.size(), size_t(2));
    QCOMPARE(back.zones[1].source.wkt, p.zones[1].source.wkt);
    QCOMPARE(back.filter.types, p.filter.types);
    QCOMPARE(back.style.layer(MapLayer::Zones).colour, QColor(10, 200, 30));
    QCOMPARE(back.scenario.cellSize, 25.0);
    QCOMPARE(back.gridRequest().zone.wkt, p.zones[1].source.wkt); // the selected zone
    QCOMPARE(back.gridRequest(0).zone.value, QStringLiteral("7"));
    QCOMPARE(back.sweeps, p.sweeps);
    QCOMPARE(back.backgrounds.size(), size_t(3));
    QCOMPARE(back.backgrounds[1].layer, QStringLiteral("pumps"));
    QCOMPARE(back.backgrounds[1].colour, QStringLiteral("#ff8800"));
    QVERIFY(!back.backgrounds[1].visible);
    QCOMPARE(back.backgrounds[0].opacity, 0.4);
}

void TestStudioProject::pathsAreRelativeToTheProjectFile()
{
    QTemporaryDir dir;
    QVERIFY(QDir(dir.path()).mkpath(QStringLiteral("projects")));
    const StudioProject p = sampleProject(dir.path());
    const QString file = dir.filePath(QStringLiteral("projects/city.patrolproj"));
    p.save(file);
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QJsonObject o = QJsonDocument::fromJson(f.readAll()).object();
    QCOMPARE(o.value(QStringLiteral("format")).toString(), QStringLiteral("patrolstudio-project"));
    QCOMPARE(o.value(QStringLiteral("version")).toInt(), 1);
    QCOMPARE(o.value(QStringLiteral("streets")).toObject().value(QStringLiteral("path")).toString(), QStringLiteral("../data/streets.gpkg"));
    QCOMPARE(o.value(QStringLiteral("runs")).toArray().at(0).toString(), QStringLiteral("../runs/first"));
    QCOMPARE(o.value(QStringLiteral("sweeps")).toArray().at(0).toString(), QStringLiteral("../sweeps/seeds"));
    const QJsonArray backgrounds = o.value(QStringLiteral("backgrounds")).toArray();
    QCOMPARE(backgrounds.at(0).toObject().value(QStringLiteral("path")).toString(), QStringLiteral("../data/orthophoto.tif"));
    // A connection string is not a path: it is kept as written.
    QCOMPARE(backgrounds.at(2).toObject().value(QStringLiteral("path")).toString(), QStringLiteral("WMS:https://example.org/wms"));
    // Moving the whole folder keeps the project working: the paths follow the file.
    QTemporaryDir other;
    QVERIFY(QFile::copy(file, other.filePath(QStringLiteral("moved.patrolproj"))));
    const StudioProject moved = StudioProject::load(other.filePath(QStringLiteral("moved.patrolproj")));
    QCOMPARE(moved.streets.path, QDir::cleanPath(other.path() + QStringLiteral("/../data/streets.gpkg")));
}

void TestStudioProject::bundledSampleOpens()
{
    const StudioProject p = StudioProject::load(TestPaths::resources(u"/samples/mesa/mesa.patrolproj"));
    QCOMPARE(p.streets.path, QDir::cleanPath(TestPaths::sampleData(u"/mesa/streets.shp")));
    QCOMPARE(p.crimes.path, QDir::cleanPath(TestPaths::sampleData(u"/mesa/crimes.shp")));
    QCOMPARE(p.zones.size(), size_t(1));
    QCOMPARE(p.zones[0].source.path, QDir::cleanPath(TestPaths::resources(u"/samples/mesa/zone.geojson")));
    QVERIFY(QFile::exists(p.zones[0].source.path));
    QCOMPARE(p.scenario.cellSize, 50.0);
    QCOMPARE(p.scenario.steps, 50);
    QCOMPARE(p.scenario.snapDistance, 100.0);
    QVERIFY(p.style.logScale);
}

void TestStudioProject::rejectsBadFiles_data()
{
    QTest::addColumn<QByteArray>("content");
    QTest::addColumn<QString>("message");
    QTest::newRow("not json") << QByteArray("{\"format\": ") << QStringLiteral("not valid JSON at byte");
    QTest::newRow("array") << QByteArray("[1, 2]") << QStringLiteral("expected a JSON object");
    QTest::newRow("other format") << QByteArray(R"({"format": "qgis", "version": 1})") << QStringLiteral("this is not a PatrolStudio project");
    QTest::newRow("future version") << QByteArray(R"({"format": "patrolstudio-project", "version": 7})")
                                    << QStringLiteral("written by a newer PatrolStudio (format version 7; this one reads up to 1)");
    QTest::newRow("no version") << QByteArray(R"({"format": "patrolstudio-project"})") << QStringLiteral("field \"version\" must be a whole number");
    QTest::newRow("cell size text") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "scenario": {"cell_size": "big"}})")
                                    << QStringLiteral("field \"scenario.cell_size\" must be a number");
    // The studio's spin box starts at 5 m and `patrol grid` refuses less: so does the project.
    QTest::newRow("cell size 1 m") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "scenario": {"cell_size": 1}})")
                                   << QStringLiteral("field \"scenario.cell_size\" is 1: the cell size is absurdly small (expected 5 to 1000 m)");
    QTest::newRow("no steps") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "scenario": {"steps": 0}})")
                              << QStringLiteral("field \"scenario.steps\" is 0: the shift length must be a positive number of steps");
    QTest::newRow("steps beyond int") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "scenario": {"steps": 1e111}})")
                                      << QStringLiteral("field \"scenario.steps\" must be a whole number");
    QTest::newRow("half a step") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "scenario": {"steps": 2.5}})")
                                 << QStringLiteral("field \"scenario.steps\" must be a whole number");
    QTest::newRow("selected zone beyond int") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "selected_zone": 1e111})")
                                              << QStringLiteral("field \"selected_zone\" must be a whole number");
    QTest::newRow("version beyond int") << QByteArray(R"({"format": "patrolstudio-project", "version": 1e111})")
                                        << QStringLiteral("written by a newer PatrolStudio");
    QTest::newRow("background not an object") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "backgrounds": [3]})")
                                              << QStringLiteral("field \"backgrounds[0]\" must be an object");
    QTest::newRow("background opacity 2") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "backgrounds": [{"path": "a.tif", "opacity": 2}]})")
                                          << QStringLiteral("backgrounds[0]: field \"opacity\" must be a number from 0 to 1");
    QTest::newRow("zone without source") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "zones": [{"name": "A"}]})")
                                         << QStringLiteral("field \"zones[0].path\" must be a polygon file");
    QTest::newRow("no such filter day") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "filter": {"from": "2020-02-30"}})")
                                        << QStringLiteral("crime filter \"from\" is \"2020-02-30\"; expected a date as yyyy-MM-dd");
    QTest::newRow("bad style") << QByteArray(R"({"format": "patrolstudio-project", "version": 1, "style": {"logScale": 3}})")
                               << QStringLiteral("\"logScale\" must be true or false");
}

void TestStudioProject::rejectsBadFiles()
{
    QFETCH(QByteArray, content);
    QFETCH(QString, message);
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("bad.patrolproj"));
    QFile f(file);
    QVERIFY(f.open(QIODevice::WriteOnly));
    f.write(content);
    f.close();
    try {
        StudioProject::load(file);
        QFAIL("expected PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(message), qPrintable(e.message()));
        QVERIFY2(e.message().contains(file), qPrintable(e.message()));
    }
    try {
        StudioProject::load(dir.filePath(QStringLiteral("missing.patrolproj")));
        QFAIL("expected PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY(e.message().contains(QStringLiteral("no such file")));
    }
}

void TestStudioProject::failedSaveKeepsThePreviousFile()
{
    QTemporaryDir dir;
    const QString file = dir.filePath(QStringLiteral("city.patrolproj"));
    sampleProject(dir.path()).save(file);
    QFile f(file);
    QVERIFY(f.open(QIODevice::ReadOnly));
    const QByteArray before = f.readAll();
    f.close();
    // Saving into a folder that does not exist fails with the path in the message...
    const QString bad = dir.filePath(QStringLiteral("no/such/folder/city.patrolproj"));
    try {
        StudioProject().save(bad);
        QFAIL("expected PatrolError");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(bad), qPrintable(e.message()));
    }
    QVERIFY(!QFile::exists(bad));
    // ...and a save goes through a temporary file: no partial file is ever seen next to the project.
    QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("city.patrolproj")});
    QVERIFY(f.open(QIODevice::ReadOnly));
    QCOMPARE(f.readAll(), before);
}

QTEST_GUILESS_MAIN(TestStudioProject)
#include "TestStudioProject.moc"
