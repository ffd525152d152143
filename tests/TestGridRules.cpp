#include "Feedback.h"
#include "GridFixture.h"
#include "PatrolError.h"
#include "grid/GridBuilder.h"

#include <QTemporaryDir>
#include <QtTest>

#include <cmath>

using namespace patrol;
using namespace patrol::test;

// grid-rules.md rules a–j on hand-built fixtures in EPSG:32631 (see GridFixture.h for the local
// (u, v) coordinates and the cell numbering). Every expected value is worked out in the comments.
class TestGridRules : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    int m_count = 0;

    static QString line(std::initializer_list<std::pair<double, double>> points)
    {
        QStringList p;
        for (const auto &[u, v] : points)
            p << xy(u, v);
        return QStringLiteral("LINESTRING(%1)").arg(p.join(QStringLiteral(", ")));
    }
    static QString point(double u, double v) { return QStringLiteral("POINT(%1)").arg(xy(u, v)); }
    static QString polygon(std::initializer_list<std::pair<double, double>> points)
    {
        QStringList p;
        for (const auto &[u, v] : points)
            p << xy(u, v);
        p << p.first();
        return QStringLiteral("POLYGON((%1))").arg(p.join(QStringLiteral(", ")));
    }

    // One GeoPackage with the layers streets, crimes and zone; returns the request.
    GridRequest fixture(const QStringList &streets, const QStringList &crimes, const QString &zone)
    {
        const QString path = m_dir.filePath(QStringLiteral("fixture%1.gpkg").arg(++m_count));
        const bool ok = writeLayer(path, "streets", wkbUnknown, streets) && writeLayer(path, "crimes", wkbUnknown, crimes)
            && writeLayer(path, "zone", wkbPolygon, {zone});
        if (!ok)
            qFatal("cannot write the fixture");
        GridRequest r;
        r.streets = {path, QStringLiteral("streets"), {}};
        r.crimes.path = path;
        r.crimes.layer = QStringLiteral("crimes");
        r.zone.path = path;
        r.zone.layer = QStringLiteral("zone");
        return r;
    }

    static std::vector<CellIndex> cells(std::initializer_list<std::pair<int, int>> colRow)
    {
        std::vector<CellIndex> out;
        for (const auto &[c, r] : colRow)
            out.push_back({kRow0 + r, kCol0 + c});
        return out;
    }

    static void checkCell(const GridCell &cell, int node, int c, int r, bool zone, std::vector<CellIndex> neighbours, int crimes)
    {
        QCOMPARE(cell.node, node);
        QCOMPARE(cell.col, kCol0 + c);
        QCOMPARE(cell.row, kRow0 + r);
        QCOMPARE(cell.zone, zone);
        QVERIFY(cell.walkable);
        QCOMPARE(cell.streetNeighbours, neighbours);
        QCOMPARE(cell.crimes, crimes);
    }

private Q_SLOTS:
    void initTestCase() { QVERIFY(m_dir.isValid()); }

    // A street exactly on the grid line v = 100, from u = 10 to u = 190. Closed squares (rule d):
    // it touches rows 1 ([50, 100]) and 2 ([100, 150]) in cols 0..3 (u = 10 and 190 are inside
    // cols 0 and 3): 8 walkable cells, one feature, so every pair of 8-neighbours among them are
    // street neighbours (rule e). Zone [0, 200] x [0, 200]: all 8 centres strictly inside; box
    // rows 1..2, cols 0..3 (rule f); all kept (rule g). Node order (rule i): row 2 cols 0..3 are
    // nodes 0..3, row 1 cols 0..3 nodes 4..7. Edges: 3 + 3 horizontal, 4 vertical, 2 · 3
    // diagonal = 16.
    // Crimes (rule h, D = 100): (60, 120) snaps to (60, 100), on the grid line, which the floor rule
    // puts in row 2: node 1. (130, 80) lies in row 1 but snaps north across the cell boundary to
    // (130, 100): row 2, col 2, node 2. (100, 300) is 200 m from the street: dropped, too far.
    // Rule a: the zone's centroid is at 3° E, north: EPSG:32631.
    // Rule j: total 2, so est = (1 / 2 · 100) · 50 = 2500 for nodes 1 and 2, 0 elsewhere.
    void streetOnGridLine()
    {
        GridRequest r = fixture({line({{10, 100}, {190, 100}})}, {point(60, 120), point(130, 80), point(100, 300)},
                                polygon({{0, 0}, {200, 0}, {200, 200}, {0, 200}}));
        const GridBuildResult result = GridBuilder::build(r);
        const GridStatistics &s = result.statistics;
        QCOMPARE(result.epsg, 32631);
        QCOMPARE(s.walkableCells, 8);
        QCOMPARE(s.keptNodes, 8);
        QCOMPARE(s.zoneNodes, 8);
        QCOMPARE(s.auxiliaryNodes, 0);
        QCOMPARE(s.edges, 16);
        QCOMPARE(s.boxRowMin, kRow0 + 1);
        QCOMPARE(s.boxRowMax, kRow0 + 2);
        QCOMPARE(s.boxColMin, kCol0 + 0);
        QCOMPARE(s.boxColMax, kCol0 + 3);
        const CellTable &t = result.cells;
        QCOMPARE(t.size(), 8);
        // Node 0 = (col 0, row 2): neighbours E (1, 2), S (0, 1), SE (1, 1), in node order.
        checkCell(t.cell(0), 0, 0, 2, true, cells({{1, 2}, {0, 1}, {1, 1}}), 0);
        // Node 1 = (col 1, row 2): W, E, SW, S, SE.
        checkCell(t.cell(1), 1, 1, 2, true, cells({{0, 2}, {2, 2}, {0, 1}, {1, 1}, {2, 1}}), 1);
        checkCell(t.cell(2), 2, 2, 2, true, cells({{1, 2}, {3, 2}, {1, 1}, {2, 1}, {3, 1}}), 1);
        checkCell(t.cell(3), 3, 3, 2, true, cells({{2, 2}, {2, 1}, {3, 1}}), 0);
        // Node 5 = (col 1, row 1): NW, N, NE, W, E.
        checkCell(t.cell(5), 5, 1, 1, true, cells({{0, 2}, {1, 2}, {2, 2}, {0, 1}, {2, 1}}), 0);
        checkCell(t.cell(7), 7, 3, 1, true, cells({{2, 2}, {3, 2}, {2, 1}}), 0);
        QCOMPARE(t.cell(1).est, 2500.0);
        QCOMPARE(t.cell(2).est, 2500.0);
        QCOMPARE(t.cell(4).est, 0.0);
        QCOMPARE(s.crimePoints, 3);
        QCOMPARE(s.crimesKept, 2);
        QCOMPARE(s.crimesInZoneNodes, 2);
        QCOMPARE(s.crimesDroppedTooFar, 1);
        QCOMPARE(s.crimesDroppedOutsideKept, 0);
        QCOMPARE(result.snappedCrimes[2].fate, CrimeFate::TooFarFromStreet);
        QCOMPARE(result.snappedCrimes[2].snapDistance, 200.0);
        QCOMPARE(result.snappedCrimes[1].snapped, QPointF(kX0 + 130, kY0 + 100));
        QCOMPARE(result.snappedCrimes[1].node, 2);
        // Both snapped crimes are 20 m from the street.
        QCOMPARE(s.medianSnapDistance, 20.0);
        QCOMPARE(s.maxSnapDistance, 20.0);
        QVERIFY(result.warnings.isEmpty());
    }

    // The diagonal street (210, 170) -> (280, 240) (v = u - 40) crosses v = 200 at u = 240 and u = 250
    // at v = 210,
    // so it touches (col 4, row 3), (col 4, row 4) and (col 5, row 4), and not (col 5, row 3): the
    // same feature makes (4, 3) and (5, 4) diagonal street neighbours. Zone [200, 300] x [150, 250].
    // Box rows 3..4, cols 4..5. Nodes: (4, 4) = 0, (5, 4) = 1, (4, 3) = 2. Edges 0-1, 0-2 and the
    // diagonal 1-2. No crime is within 100 m... (500, 500) is ~335 m away: too far, so no crime kept
    // and a warning (sigma is zero).
    void diagonalStreet()
    {
        GridRequest r = fixture({line({{210, 170}, {280, 240}})}, {point(500, 500)}, polygon({{200, 150}, {300, 150}, {300, 250}, {200, 250}}));
        const GridBuildResult result = GridBuilder::build(r);
        const CellTable &t = result.cells;
        QCOMPARE(result.statistics.walkableCells, 3);
        QCOMPARE(t.size(), 3);
        checkCell(t.cell(0), 0, 4, 4, true, cells({{5, 4}, {4, 3}}), 0);
        checkCell(t.cell(1), 1, 5, 4, true, cells({{4, 4}, {4, 3}}), 0);
        checkCell(t.cell(2), 2, 4, 3, true, cells({{4, 4}, {5, 4}}), 0);
        const std::vector<std::pair<int, int>> edges{{0, 1}, {0, 2}, {1, 2}};
        QCOMPARE(t.edges(false), edges);
        QCOMPARE(result.statistics.edges, 3);
        QCOMPARE(result.statistics.crimesKept, 0);
        QCOMPARE(result.statistics.crimesDroppedTooFar, 1);
        QCOMPARE(result.warnings.size(), 1);
        QVERIFY(result.warnings.first().contains(QStringLiteral("sigma is zero")));
        QCOMPARE(t.cell(0).est, 0.0);
    }

    // Tie in rule h: two vertical streets at u = 100 and u = 150 (v from 10 to 190); the crime at
    // (125, 60) is exactly 25 m from both (same t, same |q - p|²). The first segment in layer order
    // wins. Snapped to u = 100 the floor rule gives col 2 (u in [100, 150)); snapped to u = 150, col 3.
    // Row: v = 60 -> row 1.
    void snapTieKeepsFirstSegment_data()
    {
        QTest::addColumn<bool>("swap");
        QTest::addColumn<int>("expectedCol");
        QTest::newRow("u=100 first") << false << 2;
        QTest::newRow("u=150 first") << true << 3;
    }
    void snapTieKeepsFirstSegment()
    {
        QFETCH(bool, swap);
        QFETCH(int, expectedCol);
        QStringList streets{line({{100, 10}, {100, 190}}), line({{150, 10}, {150, 190}})};
        if (swap)
            std::swap(streets[0], streets[1]);
        GridRequest r = fixture(streets, {point(125, 60)}, polygon({{0, 0}, {250, 0}, {250, 200}, {0, 200}}));
        const GridBuildResult result = GridBuilder::build(r);
        // Walkable: cols 1..3 x rows 0..3 (each street touches the two columns beside its line).
        QCOMPARE(result.statistics.walkableCells, 12);
        QCOMPARE(result.statistics.crimesKept, 1);
        const SnappedCrime &c = result.snappedCrimes[0];
        QCOMPARE(c.snapDistance, 25.0);
        QCOMPARE(c.snapped.x(), kX0 + (swap ? 150 : 100));
        const GridCell &cell = result.cells.cell(c.node);
        QCOMPARE(cell.col, kCol0 + expectedCol);
        QCOMPARE(cell.row, kRow0 + 1);
        QCOMPARE(cell.crimes, 1);
        QCOMPARE(cell.est, 5000.0); // (1 / 1 · 100) · 50
    }

    // Auxiliary cells, a candidate with no street neighbour in the box, a candidate with no street
    // neighbour at all, and a MultiPoint crime.
    // Streets: G1 (10, 25)-(190, 25): row 0, cols 0..3. G2 (10, 125)-(90, 125): row 2, cols 0..1.
    // G3 (260, 120)-(270, 130): only (col 5, row 2). G4 (325, 25)-(325, -90): col 6, rows 0, -1, -2.
    // Walkable: 4 + 2 + 1 + 3 = 10.
    // Zone: the L (0,0) (350,0) (350,100) (50,100) (50,150) (0,150). Centres inside: row 0 cols 0..6
    // (v = 25), and (col 0, row 2) = (25, 125); (col 1, row 2) = (75, 125) is outside (u > 50).
    // Zone walkable cells: (0..3, 0), (6, 0), (0, 2): box rows 0..2, cols 0..6 (rule f).
    // Candidates: those 6 plus (1, 2) and (5, 2) (outside the zone: auxiliary candidates).
    // Rule g: (5, 2) has no street neighbour at all; (6, 0) has only (6, -1), outside the box: both
    // dropped. Kept: (0, 2) = 0, (1, 2) = 1 (auxiliary), (0, 0) = 2, (1, 0) = 3, (2, 0) = 4,
    // (3, 0) = 5. M = 6, |C| = 5, aux 1. Edges 0-1, 2-3, 3-4, 4-5.
    // Crimes: k1 (75, 135) -> (75, 125), 10 m, node 1 (auxiliary). A MultiPoint of (30, 30) and
    // (35, 20): two crimes, both 5 m from G1, node 2. k4 (265, 140): on G3, t = ((5·10 + 20·10) /
    // 200) = 1.25 -> 1, q = (270, 130), |(-5, 10)| = √125; its cell (5, 2) is not kept: dropped.
    // Total 3 (the auxiliary cell's crime included): est(1) = (1/3 · 100) · 50, est(2) =
    // (2/3 · 100) · 50. Snap distances 5, 5, 10, √125: median 7.5, max √125.
    void auxiliaryCellsAndDroppedCandidates()
    {
        GridRequest r = fixture({line({{10, 25}, {190, 25}}), line({{10, 125}, {90, 125}}), line({{260, 120}, {270, 130}}),
                                 line({{325, 25}, {325, -90}})},
                                {point(75, 135), QStringLiteral("MULTIPOINT((%1), (%2))").arg(xy(30, 30), xy(35, 20)), point(265, 140)},
                                polygon({{0, 0}, {350, 0}, {350, 100}, {50, 100}, {50, 150}, {0, 150}}));
        const GridBuildResult result = GridBuilder::build(r);
        const GridStatistics &s = result.statistics;
        QCOMPARE(s.walkableCells, 10);
        QCOMPARE(s.boxRowMin, kRow0 + 0);
        QCOMPARE(s.boxRowMax, kRow0 + 2);
        QCOMPARE(s.boxColMin, kCol0 + 0);
        QCOMPARE(s.boxColMax, kCol0 + 6);
        QCOMPARE(s.keptNodes, 6);
        QCOMPARE(s.zoneNodes, 5);
        QCOMPARE(s.auxiliaryNodes, 1);
        const CellTable &t = result.cells;
        checkCell(t.cell(0), 0, 0, 2, true, cells({{1, 2}}), 0);
        checkCell(t.cell(1), 1, 1, 2, false, cells({{0, 2}}), 1);
        checkCell(t.cell(2), 2, 0, 0, true, cells({{1, 0}}), 2);
        checkCell(t.cell(5), 5, 3, 0, true, cells({{2, 0}}), 0);
        QVERIFY(!t.nodeAt({kRow0 + 2, kCol0 + 5}));
        QVERIFY(!t.nodeAt({kRow0 + 0, kCol0 + 6}));
        const std::vector<std::pair<int, int>> edges{{0, 1}, {2, 3}, {3, 4}, {4, 5}};
        QCOMPARE(t.edges(false), edges);
        QCOMPARE(s.crimePoints, 4);
        QCOMPARE(s.crimesKept, 3);
        QCOMPARE(s.crimesInZoneNodes, 2);
        QCOMPARE(s.crimesDroppedOutsideKept, 1);
        QCOMPARE(s.crimesDroppedTooFar, 0);
        QCOMPARE(t.cell(1).est, 1.0 / 3.0 * 100.0 * 50.0);
        QCOMPARE(t.cell(2).est, 2.0 / 3.0 * 100.0 * 50.0);
        QVERIFY(t.cell(1).est == 1.0 / 3.0 * 100.0 * 50.0);
        QVERIFY(t.cell(2).est == 2.0 / 3.0 * 100.0 * 50.0);
        QCOMPARE(result.snappedCrimes[3].fate, CrimeFate::OutsideKeptCells);
        QCOMPARE(result.snappedCrimes[3].snapDistance, std::sqrt(125.0));
        QCOMPARE(s.medianSnapDistance, 7.5);
        QCOMPARE(s.maxSnapDistance, std::sqrt(125.0));
    }

    // Rule c: a centre exactly on the zone boundary is outside. G1 (10, 25)-(190, 25) gives cols
    // 0..3 of row 0. The zone [0, 200] x [0, 100] has a notch (100, 0) (150, 50) (150, 0) whose edge
    // (100, 0)-(150, 50) passes exactly through the centre (125, 25) of col 2: that cell is an
    // auxiliary cell; cols 0, 1 and 3 are zone cells. Box cols 0..3, all 4 kept.
    // With D = 0 (no snapping) the raw crime (125, 40) counts in col 2 (rule h).
    void centreOnBoundaryIsOutside()
    {
        GridRequest r = fixture({line({{10, 25}, {190, 25}})}, {point(125, 40)},
                                polygon({{0, 0}, {100, 0}, {150, 50}, {150, 0}, {200, 0}, {200, 100}, {0, 100}}));
        r.parameters.snapDistance = 0.0;
        const GridBuildResult result = GridBuilder::build(r);
        const CellTable &t = result.cells;
        QCOMPARE(t.size(), 4);
        QCOMPARE(t.cell(0).zone, true);
        QCOMPARE(t.cell(1).zone, true);
        QCOMPARE(t.cell(2).zone, false);
        QCOMPARE(t.cell(3).zone, true);
        QCOMPARE(result.statistics.auxiliaryNodes, 1);
        QCOMPARE(t.cell(2).crimes, 1);
        QCOMPARE(result.snappedCrimes[0].snapDistance, 0.0);
        QCOMPARE(result.snappedCrimes[0].snapped, QPointF(kX0 + 125, kY0 + 40));
        QCOMPARE(result.statistics.crimesInZoneNodes, 0);
    }

    // The same streets through other OGR formats give the same table as the GeoPackage.
    void otherFormats_data()
    {
        QTest::addColumn<QString>("driver");
        QTest::addColumn<QString>("file");
        QTest::newRow("FlatGeobuf") << QStringLiteral("FlatGeobuf") << QStringLiteral("streets.fgb");
        QTest::newRow("Shapefile") << QStringLiteral("ESRI Shapefile") << QStringLiteral("streets.shp");
        QTest::newRow("GeoJSON") << QStringLiteral("GeoJSON") << QStringLiteral("streets.geojson");
    }
    void otherFormats()
    {
        QFETCH(QString, driver);
        QFETCH(QString, file);
        const QStringList streets{line({{10, 100}, {190, 100}}), QStringLiteral("MULTILINESTRING((%1, %2), (%3, %4))").arg(xy(10, 25), xy(60, 25), xy(120, 160), xy(180, 160))};
        GridRequest r = fixture(streets, {point(60, 120), point(130, 80)}, polygon({{0, 0}, {200, 0}, {200, 200}, {0, 200}}));
        const GridBuildResult reference = GridBuilder::build(r);
        const QString path = m_dir.filePath(QString::number(++m_count) + file);
        QVERIFY(writeLayer(path, "streets", wkbUnknown, streets, 32631, driver.toUtf8().constData()));
        r.streets = {path, {}, {}};
        const GridBuildResult other = GridBuilder::build(r);
        QCOMPARE(other.statistics.streetFeatures, 2);
        QVERIFY(other.cells == reference.cells);
        // The MultiLineString is one feature (rule e): its parts (cols 0..1, row 0) and (cols 2..3,
        // row 3) are not 8-neighbours of each other, and 8 + 2 + 2 cells are walkable.
        QCOMPARE(other.statistics.walkableCells, 12);
    }

    // A zone chosen by attribute: the second polygon of the layer, whose id is 1.
    void zoneByAttribute()
    {
        GridRequest r = fixture({line({{10, 25}, {190, 25}}), line({{10, 525}, {190, 525}})}, {point(30, 30)},
                                polygon({{0, 0}, {200, 0}, {200, 100}, {0, 100}}));
        const QString zones = m_dir.filePath(QStringLiteral("zones.gpkg"));
        QVERIFY(writeLayer(zones, "zones", wkbPolygon, {polygon({{0, 0}, {200, 0}, {200, 100}, {0, 100}}), polygon({{0, 500}, {200, 500}, {200, 600}, {0, 600}})}));
        r.zone = {};
        r.zone.path = zones;
        r.zone.attribute = QStringLiteral("id");
        r.zone.value = QStringLiteral("1");
        const GridBuildResult result = GridBuilder::build(r);
        QCOMPARE(result.cells.size(), 4);
        QCOMPARE(result.cells.cell(0).row, kRow0 + 10); // v = 525: row 10
        r.zone.value = QStringLiteral("0");
        QCOMPARE(GridBuilder::build(r).cells.cell(0).row, kRow0 + 0);
        r.zone.value = QStringLiteral("7");
        QVERIFY_THROWS_EXCEPTION(PatrolError, GridBuilder::build(r));
    }

    // A canceled feedback stops the build with "canceled"; so does a cancel from the progress
    // callback, the way a GUI cancel button arrives mid-build.
    void cancellation()
    {
        GridRequest r = fixture({line({{10, 25}, {190, 25}})}, {point(30, 30)}, polygon({{0, 0}, {200, 0}, {200, 100}, {0, 100}}));
        Feedback before;
        before.cancel();
        QVERIFY_THROWS_EXCEPTION(PatrolError, GridBuilder::build(r, &before));
        Feedback during;
        during.setProgressIntervalMs(0);
        during.setProgressCallback([&](double p) {
            if (p > 10.0)
                during.cancel();
        });
        try {
            GridBuilder::build(r, &during);
            QFAIL("not canceled");
        } catch (const PatrolError &e) {
            QCOMPARE(e.message(), QStringLiteral("canceled"));
        }
        Feedback fine;
        GridBuilder::build(r, &fine);
        QCOMPARE(fine.progress(), 100.0);
    }

    // Rule a in the south: a WKT zone at 33.9° S, 18.4° E -> zone floor(198.4 / 6) + 1 = 34,
    // south: EPSG:32734. Streets and crimes in EPSG:4326 (GeoJSON) around it.
    void southernZone()
    {
        const QString streets = m_dir.filePath(QStringLiteral("south-streets.geojson"));
        const QString crimes = m_dir.filePath(QStringLiteral("south-crimes.geojson"));
        QVERIFY(writeLayer(streets, "streets", wkbLineString, {QStringLiteral("LINESTRING(18.40 -33.90, 18.41 -33.90)")}, 4326, "GeoJSON"));
        QVERIFY(writeLayer(crimes, "crimes", wkbPoint, {QStringLiteral("POINT(18.405 -33.9001)")}, 4326, "GeoJSON"));
        GridRequest r;
        r.streets.path = streets;
        r.crimes.path = crimes;
        r.zone.wkt = QStringLiteral("POLYGON((18.399 -33.905, 18.411 -33.905, 18.411 -33.895, 18.399 -33.895, 18.399 -33.905))");
        const GridBuildResult result = GridBuilder::build(r);
        QCOMPARE(result.epsg, 32734);
        QCOMPARE(result.statistics.crimesKept, 1);
        QVERIFY(result.cells.size() > 10);
    }
};

QTEST_GUILESS_MAIN(TestGridRules)
#include "TestGridRules.moc"
