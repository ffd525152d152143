#include "grid/GridRequest.h"
#include "grid/GridStatistics.h"

#include <QtTest>

using namespace patrol;

// GridRequest, GridParameters and GridStatistics survive toJson/fromJson; missing keys take the
// defaults.
class TestGridJson : public QObject
{
    Q_OBJECT

private Q_SLOTS:
    void requestRoundTrip()
    {
        GridRequest r;
        r.streets = {QStringLiteral("a.osm.bz2"), QStringLiteral("lines"), QStringLiteral("EPSG:4326")};
        r.crimes.path = QStringLiteral("c.csv");
        r.crimes.layer = QStringLiteral("c");
        r.crimes.xColumn = QStringLiteral("lon");
        r.crimes.yColumn = QStringLiteral("lat");
        r.crimes.crs = QStringLiteral("EPSG:4326");
        r.crimes.typeField = QStringLiteral("kind");
        r.crimes.dateField = QStringLiteral("when");
        r.zone.path = QStringLiteral("z.gpkg");
        r.zone.layer = QStringLiteral("districts");
        r.zone.attribute = QStringLiteral("name");
        r.zone.value = QStringLiteral("3");
        r.zone.wkt = QStringLiteral("POLYGON((0 0, 1 0, 1 1, 0 0))");
        r.zone.crs = QStringLiteral("EPSG:25830");
        r.parameters = {25.0, 40, 0.0};
        const GridRequest back = GridRequest::fromJson(r.toJson());
        QCOMPARE(back.toJson(), r.toJson());
        QCOMPARE(back.crimes.dateField, QStringLiteral("when"));
        QCOMPARE(back.parameters.cellSize, 25.0);
        QCOMPARE(back.parameters.steps, 40);
        QCOMPARE(back.parameters.snapDistance, 0.0);
        const GridParameters defaults = GridParameters::fromJson({});
        QCOMPARE(defaults.cellSize, 50.0);
        QCOMPARE(defaults.steps, 50);
        QCOMPARE(defaults.snapDistance, 100.0);
    }

    void statisticsRoundTrip()
    {
        GridStatistics s;
        s.workingCrs = QStringLiteral("EPSG:32612");
        s.keptNodes = 311;
        s.zoneNodes = 308;
        s.auxiliaryNodes = 3;
        s.edges = 360;
        s.walkableCells = 575;
        s.zoneAreaKm2 = 1.6938149297404803;
        s.crimeDensityPerKm2 = 169 / 1.6938149297404803;
        s.boxRowMin = 73939;
        s.boxRowMax = 73965;
        s.boxColMin = 8441;
        s.boxColMax = 8466;
        s.crimePoints = 287;
        s.crimesKept = 170;
        s.crimesInZoneNodes = 169;
        s.crimesDroppedOutsideKept = 117;
        s.medianSnapDistance = 29.888523222546432;
        s.maxSnapDistance = 99.47138823861314;
        s.streetFeatures = 293;
        s.streetSegments = 303;
        const GridStatistics back = GridStatistics::fromJson(s.toJson());
        QCOMPARE(back.toJson(), s.toJson());
        QVERIFY(back.zoneAreaKm2 == s.zoneAreaKm2);
        QVERIFY(back.medianSnapDistance == s.medianSnapDistance);
        QCOMPARE(back.boxColMax, 8466);
    }
};

QTEST_GUILESS_MAIN(TestGridJson)
#include "TestGridJson.moc"
