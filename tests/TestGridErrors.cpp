#include "GridCli.h"
#include "GridFixture.h"
#include "TestPaths.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QtTest>

using namespace patrol::test;

// Every kind of bad input, through `patrol grid`: a non-zero exit, a message that
// names the file or flag and what was expected, and no output file left behind.
class TestGridErrors : public QObject
{
    Q_OBJECT

private:
    QTemporaryDir m_dir;
    QString m_fixture; // GeoPackage with streets (two far-apart lines), crimes and zone layers

    QString path(const QString &name) const { return m_dir.filePath(name); }

    void writeText(const QString &name, const QByteArray &content)
    {
        QFile f(path(name));
        QVERIFY(f.open(QIODevice::WriteOnly));
        f.write(content);
    }

    static QStringList mesa(const QString &streets = TestPaths::sampleData(u"/mesa/streets.shp"),
                            const QString &crimes = TestPaths::sampleData(u"/mesa/crimes.shp"))
    {
        return {QStringLiteral("--streets"), streets, QStringLiteral("--crimes"), crimes};
    }
    static QStringList mesaZone() { return {QStringLiteral("--zone"), TestPaths::resources(u"/samples/mesa/zone.geojson")}; }

private Q_SLOTS:
    void initTestCase()
    {
        QVERIFY(m_dir.isValid());
        const QString sample = TestPaths::sampleData(u"/mesa/");
        // Streets without their .prj (no CRS), and a truncated copy (the .shp cut to 60 %).
        for (const char *ext : {"shp", "shx", "dbf"})
            QVERIFY(QFile::copy(sample + QStringLiteral("streets.") + QLatin1String(ext), path(QStringLiteral("noprj.") + QLatin1String(ext))));
        for (const char *ext : {"shp", "shx", "dbf", "prj"})
            QVERIFY(QFile::copy(sample + QStringLiteral("streets.") + QLatin1String(ext), path(QStringLiteral("cut.") + QLatin1String(ext))));
        QFile cut(path(QStringLiteral("cut.shp")));
        QVERIFY(cut.resize(cut.size() * 6 / 10));
        writeText(QStringLiteral("garbage.gpkg"), "this is not a GeoPackage\n");
        writeText(QStringLiteral("cols.csv"), "a,b\n1,2\n");
        writeText(QStringLiteral("notnum.csv"), "x,y\n-111.8,33.41\n-111.81,33.42\nabc,33.43\n");
        writeText(QStringLiteral("range.csv"), "lon,lat\n-111.8,33.41\n-111.8,95\n");
        writeText(QStringLiteral("badref.jsonl"), R"({"lat_idx": 1, "lon_idx": 2, "zone": "3", "street_neighbours": [], "streets": [], "street_info": {}})" "\n");
        // Streets (10, 25)-(190, 25) and (1000, 1000)-(1100, 1000); the zone (400..500, 400..500)
        // lies inside their extent but touches no street; the crime is 5 m from the first street.
        m_fixture = path(QStringLiteral("fixture.gpkg"));
        QVERIFY(writeLayer(m_fixture, "streets", wkbLineString,
                           {QStringLiteral("LINESTRING(%1, %2)").arg(xy(10, 25), xy(190, 25)),
                            QStringLiteral("LINESTRING(%1, %2)").arg(xy(1000, 1000), xy(1100, 1000))}));
        QVERIFY(writeLayer(m_fixture, "crimes", wkbPoint, {QStringLiteral("POINT(%1)").arg(xy(30, 30))}));
        QVERIFY(writeLayer(m_fixture, "far", wkbPoint, {QStringLiteral("POINT(%1)").arg(xy(5000, 5000))}));
        QVERIFY(writeLayer(m_fixture, "zone", wkbPolygon,
                           {QStringLiteral("POLYGON((%1, %2, %3, %4, %1))").arg(xy(400, 400), xy(500, 400), xy(500, 500), xy(400, 500))}));
        QVERIFY(writeLayer(m_fixture, "zone2", wkbPolygon,
                           {QStringLiteral("POLYGON((%1, %2, %3, %4, %1))").arg(xy(0, 0), xy(200, 0), xy(200, 100), xy(0, 100))}));
    }

    void badInput_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QStringList>("fragments");
        const QString fixture = m_dir.filePath(QStringLiteral("fixture.gpkg"));
        const QString missing = path(QStringLiteral("missing.shp"));

        QTest::newRow("missing file") << (mesa(missing) + mesaZone()) << QStringList{missing, QStringLiteral("does not exist")};
        QTest::newRow("unknown road type") << (mesa() + mesaZone() + QStringList{QStringLiteral("--exclude-roads"), QStringLiteral("footway,tram")})
                                           << QStringList{QStringLiteral("--exclude-roads: unknown road type \"tram\""), QStringLiteral("footway, platform, steps, cycleway or service")};
        QTest::newRow("missing zone file") << (mesa() + QStringList{QStringLiteral("--zone"), missing}) << QStringList{missing, QStringLiteral("does not exist")};
        QTest::newRow("not a GDAL file") << (mesa(path(QStringLiteral("garbage.gpkg"))) + mesaZone())
                                         << QStringList{QStringLiteral("garbage.gpkg"), QStringLiteral("is not a map file that PatrolStudio can read (GDAL: ")};
        QTest::newRow("truncated shapefile") << (mesa(path(QStringLiteral("cut.shp"))) + mesaZone())
                                             << QStringList{QStringLiteral("cut.shp"), QStringLiteral("truncated or damaged")};
        QTest::newRow("no line features") << (mesa(TestPaths::sampleData(u"/mesa/crimes.shp")) + mesaZone())
                                          << QStringList{QStringLiteral("crimes.shp"), QStringLiteral("no line features"), QStringLiteral("found Point"),
                                                        QStringLiteral("if these are crime points, give them as the crimes")};
        QTest::newRow("no point features") << (mesa(TestPaths::sampleData(u"/mesa/streets.shp"), TestPaths::sampleData(u"/mesa/streets.shp")) + mesaZone())
                                           << QStringList{QStringLiteral("streets.shp"), QStringLiteral("no point features")};
        QTest::newRow("no CRS") << (mesa(path(QStringLiteral("noprj.shp"))) + mesaZone())
                                << QStringList{QStringLiteral("noprj.shp"), QStringLiteral("has no CRS"), QStringLiteral("--streets-crs")};
        QTest::newRow("CSV without CRS") << (mesa(TestPaths::sampleData(u"/mesa/streets.shp"), path(QStringLiteral("notnum.csv"))) + mesaZone())
                                         << QStringList{QStringLiteral("notnum.csv"), QStringLiteral("--crimes-crs")};
        QTest::newRow("CSV columns missing") << (mesa(TestPaths::sampleData(u"/mesa/streets.shp"), path(QStringLiteral("cols.csv"))) + mesaZone()
                                                 + QStringList{QStringLiteral("--crimes-crs"), QStringLiteral("EPSG:4326")})
                                             << QStringList{QStringLiteral("cols.csv"), QStringLiteral("no x coordinate column"), QStringLiteral("--crimes-x")};
        QTest::newRow("CSV named column missing") << (mesa(TestPaths::sampleData(u"/mesa/streets.shp"), path(QStringLiteral("cols.csv"))) + mesaZone()
                                                      + QStringList{QStringLiteral("--crimes-crs"), QStringLiteral("EPSG:4326"), QStringLiteral("--crimes-x"), QStringLiteral("east"),
                                                                    QStringLiteral("--crimes-y"), QStringLiteral("b")})
                                                  << QStringList{QStringLiteral("cols.csv"), QStringLiteral("no column \"east\" (--crimes-x)")};
        QTest::newRow("CSV not numeric") << (mesa(TestPaths::sampleData(u"/mesa/streets.shp"), path(QStringLiteral("notnum.csv"))) + mesaZone()
                                             + QStringList{QStringLiteral("--crimes-crs"), QStringLiteral("EPSG:4326")})
                                         << QStringList{QStringLiteral("notnum.csv"), QStringLiteral("row 3"), QStringLiteral("\"abc\""), QStringLiteral("expected a number")};
        QTest::newRow("CSV out of range") << (mesa(TestPaths::sampleData(u"/mesa/streets.shp"), path(QStringLiteral("range.csv"))) + mesaZone()
                                              + QStringList{QStringLiteral("--crimes-crs"), QStringLiteral("EPSG:4326")})
                                          << QStringList{QStringLiteral("range.csv"), QStringLiteral("row 2"), QStringLiteral("out of range")};
        QTest::newRow("zone not a polygon") << (mesa() + QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("LINESTRING(-111.83 33.41, -111.82 33.42)")})
                                            << QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("not a polygon")};
        QTest::newRow("zone file not a polygon") << (mesa() + QStringList{QStringLiteral("--zone"), TestPaths::sampleData(u"/mesa/crimes.shp")})
                                                 << QStringList{QStringLiteral("crimes.shp"), QStringLiteral("not a polygon")};
        QTest::newRow("zone empty") << (mesa() + QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("POLYGON EMPTY")})
                                    << QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("empty")};
        QTest::newRow("zone self-intersecting")
            << (mesa() + QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("POLYGON((-111.84 33.41, -111.82 33.42, -111.82 33.41, -111.84 33.42, -111.84 33.41))")})
            << QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("self-intersecting")};
        QTest::newRow("zone away from the streets")
            << (mesa() + QStringList{QStringLiteral("--zone-wkt"), QStringLiteral("POLYGON((-111.5 33.0, -111.4 33.0, -111.4 33.1, -111.5 33.1, -111.5 33.0))")})
            << QStringList{QStringLiteral("zone"), QStringLiteral("does not overlap the streets")};
        QTest::newRow("zone with no walkable cell")
            << QStringList{QStringLiteral("--streets"), fixture, QStringLiteral("--streets-layer"), QStringLiteral("streets"), QStringLiteral("--crimes"), fixture,
                           QStringLiteral("--crimes-layer"), QStringLiteral("crimes"), QStringLiteral("--zone"), fixture, QStringLiteral("--zone-layer"), QStringLiteral("zone")}
            << QStringList{QStringLiteral("zone"), QStringLiteral("no walkable cell")};
        QTest::newRow("cell size 0") << (mesa() + mesaZone() + QStringList{QStringLiteral("--cell"), QStringLiteral("0")})
                                     << QStringList{QStringLiteral("--cell 0"), QStringLiteral("positive")};
        QTest::newRow("cell size negative") << (mesa() + mesaZone() + QStringList{QStringLiteral("--cell"), QStringLiteral("-50")})
                                            << QStringList{QStringLiteral("--cell -50"), QStringLiteral("5 to 1000 m")};
        QTest::newRow("cell size small") << (mesa() + mesaZone() + QStringList{QStringLiteral("--cell"), QStringLiteral("4.9")})
                                         << QStringList{QStringLiteral("--cell 4.9"), QStringLiteral("absurdly small")};
        QTest::newRow("cell size large") << (mesa() + mesaZone() + QStringList{QStringLiteral("--cell"), QStringLiteral("1001")})
                                         << QStringList{QStringLiteral("--cell 1001"), QStringLiteral("absurdly large")};
        QTest::newRow("cell size text") << (mesa() + mesaZone() + QStringList{QStringLiteral("--cell"), QStringLiteral("big")})
                                        << QStringList{QStringLiteral("--cell \"big\""), QStringLiteral("expected a number")};
        QTest::newRow("filter date not a date") << (mesa() + mesaZone() + QStringList{QStringLiteral("--filter-from"), QStringLiteral("2021-13-01")})
                                                << QStringList{QStringLiteral("--filter-from \"2021-13-01\""), QStringLiteral("expected a date as yyyy-MM-dd")};
        QTest::newRow("filter dates reversed") << (mesa() + mesaZone() + QStringList{QStringLiteral("--filter-from"), QStringLiteral("2021-03-01"),
                                                                                   QStringLiteral("--filter-to"), QStringLiteral("2021-02-01")})
                                               << QStringList{QStringLiteral("--filter-from 2021-03-01 is after --filter-to 2021-02-01")};
        QTest::newRow("filter types empty") << (mesa() + mesaZone() + QStringList{QStringLiteral("--filter-types"), QStringLiteral(",")})
                                            << QStringList{QStringLiteral("--filter-types \",\""), QStringLiteral("one or more crime types")};
        QTest::newRow("filter with reference cells")
            << QStringList{QStringLiteral("--reference-cells"), path(QStringLiteral("badref.jsonl")), QStringLiteral("--zone-id"), QStringLiteral("3"),
                           QStringLiteral("--filter-types"), QStringLiteral("theft")}
            << QStringList{QStringLiteral("--filter-types cannot be combined with --reference-cells")};
        QTest::newRow("reference file missing a field")
            << QStringList{QStringLiteral("--reference-cells"), path(QStringLiteral("badref.jsonl")), QStringLiteral("--zone-id"), QStringLiteral("3")}
            << QStringList{QStringLiteral("badref.jsonl"), QStringLiteral("line 1"), QStringLiteral("field \"walkable\" is missing")};
    }

    void badInput()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QStringList, fragments);
        QTemporaryDir out;
        const QString cells = out.filePath(QStringLiteral("cells.jsonl"));
        QStringList outputs{QStringLiteral("--out"), cells};
        if (!arguments.contains(QStringLiteral("--reference-cells")))
            outputs << QStringLiteral("--gpkg") << out.filePath(QStringLiteral("grid.gpkg")) << QStringLiteral("--stats") << out.filePath(QStringLiteral("stats.json"));
        const CliRun run = runPatrol(QStringList{QStringLiteral("grid")} + arguments + outputs);
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.startsWith(QStringLiteral("patrol grid: ")), qPrintable(run.err));
        for (const QString &f : fragments)
            QVERIFY2(run.err.contains(f), qPrintable(QStringLiteral("\"%1\" not in: %2").arg(f, run.err)));
        QVERIFY(run.out.isEmpty());
        // Nothing written, not even a temporary file.
        QCOMPARE(QDir(out.path()).entryList(QDir::Files | QDir::Hidden | QDir::NoDotAndDotDot), QStringList());
    }

    // Zero crimes kept is allowed: the outputs are written, with a warning that sigma is zero.
    void zeroCrimesKeptWarns()
    {
        QTemporaryDir out;
        const QString cells = out.filePath(QStringLiteral("cells.jsonl"));
        const CliRun run = runPatrol({QStringLiteral("grid"), QStringLiteral("--streets"), m_fixture, QStringLiteral("--streets-layer"), QStringLiteral("streets"),
                                      QStringLiteral("--crimes"), m_fixture, QStringLiteral("--crimes-layer"), QStringLiteral("far"), QStringLiteral("--zone"), m_fixture,
                                      QStringLiteral("--zone-layer"), QStringLiteral("zone2"), QStringLiteral("--out"), cells});
        QCOMPARE(run.exitCode, 0);
        QVERIFY2(run.err.contains(QStringLiteral("warning: no crime was kept")), qPrintable(run.err));
        QVERIFY(run.err.contains(QStringLiteral("sigma is zero everywhere")));
        QVERIFY(QFile::exists(cells));
    }
};

QTEST_GUILESS_MAIN(TestGridErrors)
#include "TestGridErrors.moc"
