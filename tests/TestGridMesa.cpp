#include "Feedback.h"
#include "PatrolError.h"
#include "grid/GdalSupport.h"
#include "grid/GridBuilder.h"
#include "TestPaths.h"

#include <QJsonArray>
#include <QTemporaryDir>
#include <QXmlStreamReader>
#include <QJsonDocument>
#include <QtTest>

#include <gdal_priv.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <limits>

using namespace patrol;

// The Mesa sample against ../shared/samples/mesa/expected.md (graph section), and the same build
// through the other input paths.
class TestGridMesa : public QObject
{
    Q_OBJECT

private:
    // Exact comparison of doubles (QCOMPARE on doubles is fuzzy).
    static QByteArray bits(double v) { return QByteArray::number(v, 'g', 17); }

    static GridRequest mesaRequest()
    {
        GridRequest r;
        r.streets.path = TestPaths::sampleData(u"/mesa/streets.shp");
        r.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp");
        r.zone.path = TestPaths::resources(u"/samples/mesa/zone.geojson");
        return r;
    }

private Q_SLOTS:
    void initTestCase()
    {
        GDALAllRegister();
        if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
            QFAIL("sample data missing: run scripts/setup.sh");
    }

    void expectedFigures()
    {
        const GridBuildResult r = GridBuilder::build(mesaRequest());
        const GridStatistics &s = r.statistics;
        qInfo().noquote() << QJsonDocument(s.toJson()).toJson(QJsonDocument::Compact);
        QCOMPARE(s.workingCrs, QStringLiteral("EPSG:32612"));
        QCOMPARE(r.epsg, 32612);
        QCOMPARE(s.keptNodes, 311);
        QCOMPARE(r.cells.size(), 311);
        QCOMPARE(s.zoneNodes, 308);
        QCOMPARE(s.auxiliaryNodes, 3);
        QCOMPARE(s.edges, 360);
        QCOMPARE(bits(s.zoneAreaKm2), bits(1.6938149297404803));
        QCOMPARE(s.boxRowMin, 73939);
        QCOMPARE(s.boxRowMax, 73965);
        QCOMPARE(s.boxColMin, 8441);
        QCOMPARE(s.boxColMax, 8466);
        QCOMPARE(s.walkableCells, 575);
        QCOMPARE(s.crimePoints, 287);
        QCOMPARE(s.crimesKept, 170);
        QCOMPARE(s.crimesDroppedOutsideKept, 117);
        QCOMPARE(s.crimesDroppedTooFar, 0);
        QCOMPARE(bits(s.medianSnapDistance), bits(29.888523222546432));
        QCOMPARE(bits(s.maxSnapDistance), bits(99.47138823861314));
        QCOMPARE(s.crimesInZoneNodes, 169);
        QCOMPARE(s.streetFeatures, 293);
    }

    void referenceTableWithoutSnapping()
    {
        GridRequest request = mesaRequest();
        request.parameters.snapDistance = 0.0;
        const GridBuildResult r = GridBuilder::build(request);
        const CellTable reference = CellTable::readJsonl(TestPaths::testData(u"/mesa-reference/cells.jsonl"));
        QCOMPARE(r.cells.size(), reference.size());
        for (int k = 0; k < reference.size(); ++k) {
            const QByteArray ours = CellTable::toJsonLine(r.cells.cell(k));
            const QByteArray theirs = CellTable::toJsonLine(reference.cell(k));
            QCOMPARE(ours, theirs);
        }
        QVERIFY(r.cells == reference);
    }

    // Rule h through the uniform-grid index equals the brute-force walk over every segment in layer
    // order (strictly smaller squared distance wins), bit for bit.
    void snappingEqualsBruteForce()
    {
        const GridBuildResult r = GridBuilder::build(mesaRequest());
        QCOMPARE(r.crimes.size(), size_t(287));
        for (size_t i = 0; i < r.crimes.size(); ++i) {
            const QPointF p = r.crimes[i].position;
            double best = std::numeric_limits<double>::infinity();
            QPointF q;
            for (const StreetFeature &street : r.streets) {
                for (const auto &part : street.parts) {
                    for (size_t k = 1; k < part.size(); ++k) {
                        const QPointF a = part[k - 1], b = part[k];
                        const double abx = b.x() - a.x(), aby = b.y() - a.y();
                        double t = ((p.x() - a.x()) * abx + (p.y() - a.y()) * aby) / (abx * abx + aby * aby);
                        t = std::clamp(t, 0.0, 1.0);
                        const QPointF c(a.x() + t * abx, a.y() + t * aby);
                        const double d2 = (p.x() - c.x()) * (p.x() - c.x()) + (p.y() - c.y()) * (p.y() - c.y());
                        if (d2 < best) {
                            best = d2;
                            q = c;
                        }
                    }
                }
            }
            QVERIFY(r.snappedCrimes[i].snapped.x() == q.x());
            QVERIFY(r.snappedCrimes[i].snapped.y() == q.y());
            QVERIFY(r.snappedCrimes[i].snapDistance == std::hypot(p.x() - q.x(), p.y() - q.y()));
        }
    }

    // Mesa's crimes exported to CSV (x, y in the shapefile's own CRS at full precision, plus type
    // and date columns), read back through the CSV driver: the same table.
    void csvCrimesGiveTheSameTable()
    {
        QTemporaryDir dir;
        const QString csv = dir.filePath(QStringLiteral("crimes.csv"));
        QString crsWkt;
        {
            GDALDatasetUniquePtr in(GDALDataset::Open(TestPaths::sampleData(u"/mesa/crimes.shp").toUtf8().constData(), GDAL_OF_VECTOR));
            QVERIFY(in);
            OGRLayer *layer = in->GetLayer(0);
            char *wkt = nullptr;
            layer->GetSpatialRef()->exportToWkt(&wkt);
            crsWkt = QString::fromUtf8(wkt);
            CPLFree(wkt);
            GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("CSV");
            GDALDatasetUniquePtr out(driver->Create(csv.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
            QVERIFY(out);
            OGRLayer *table = out->CreateLayer("crimes", nullptr, wkbNone, nullptr);
            for (const char *name : {"Longitude", "LAT_Y", "offense", "date"}) {
                OGRFieldDefn field(name, OFTString);
                QCOMPARE(table->CreateField(&field), OGRERR_NONE);
            }
            int i = 0;
            for (auto &feature : *layer) {
                const OGRPoint *p = feature->GetGeometryRef()->toPoint();
                OGRFeature row(table->GetLayerDefn());
                row.SetField(0, QByteArray::number(p->getX(), 'g', 17).constData());
                row.SetField(1, QByteArray::number(p->getY(), 'g', 17).constData());
                row.SetField(2, i % 2 ? "burglary" : "theft");
                row.SetField(3, "2020-01-02T03:04:05");
                QCOMPARE(table->CreateFeature(&row), OGRERR_NONE);
                ++i;
            }
            QCOMPARE(i, 287);
        }
        GridRequest request = mesaRequest();
        request.crimes.path = csv;
        request.crimes.xColumn = QStringLiteral("Longitude");
        request.crimes.yColumn = QStringLiteral("LAT_Y");
        request.crimes.crs = crsWkt;
        const GridBuildResult fromCsv = GridBuilder::build(request);
        const GridBuildResult fromShapefile = GridBuilder::build(mesaRequest());
        QVERIFY(fromCsv.cells == fromShapefile.cells);
        QCOMPARE(fromCsv.statistics.crimesKept, 170);
        QCOMPARE(fromCsv.crimes.size(), size_t(287));
        // Type and date recognised automatically ("offense", "date") and kept per crime.
        QCOMPARE(fromCsv.crimes[0].type, QStringLiteral("theft"));
        QCOMPARE(fromCsv.crimes[1].type, QStringLiteral("burglary"));
        QCOMPARE(fromCsv.crimes[5].dateTime, QStringLiteral("2020-01-02T03:04:05"));

        // Column names recognised automatically: "Longitude" is a longitude name, "LAT_Y" is not.
        request.crimes.xColumn.clear();
        QVERIFY(GridBuilder::build(request).cells == fromShapefile.cells);
        QCOMPARE(GridBuilder::build(request).warnings, QStringList());

        // One unbalanced quote in data row 2: the CSV driver joins the lines after it into that
        // row's field without an error. The 287 lines written above must be reported.
        QFile file(csv);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QByteArray text = file.readAll();
        file.close();
        const qsizetype row2 = text.indexOf('\n', text.indexOf('\n') + 1) + 1; // after the header and row 1
        const qsizetype burglary = text.indexOf("burglary", row2);
        QVERIFY(burglary > row2 && burglary < text.indexOf('\n', row2));
        text.insert(burglary, '"');
        QVERIFY(file.open(QIODevice::WriteOnly | QIODevice::Truncate));
        file.write(text);
        file.close();
        const GridBuildResult broken = GridBuilder::build(request);
        QVERIFY(broken.crimes.size() < 287);
        QVERIFY(!broken.warnings.isEmpty());
        QVERIFY2(broken.warnings[0].startsWith(QStringLiteral("crimes file %1: 287 data lines but only %2 rows were read").arg(csv).arg(broken.crimes.size())),
                 qPrintable(broken.warnings.join(QLatin1Char('\n'))));
        QVERIFY2(broken.warnings[0].contains(QStringLiteral("starting at row 2")), qPrintable(broken.warnings[0]));
    }

    // Streets without a usable geometry are skipped, counted and warned about: the Mesa streets
    // copied to a GeoPackage with one feature without geometry and one GeometryCollection added.
    void skippedGeometriesAreCounted()
    {
        QTemporaryDir dir;
        const QString gpkg = dir.filePath(QStringLiteral("streets.gpkg"));
        {
            GDALDatasetUniquePtr in(GDALDataset::Open(TestPaths::sampleData(u"/mesa/streets.shp").toUtf8().constData(), GDAL_OF_VECTOR));
            QVERIFY(in);
            OGRLayer *source = in->GetLayer(0);
            GDALDatasetUniquePtr out(GetGDALDriverManager()->GetDriverByName("GPKG")->Create(gpkg.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
            QVERIFY(out);
            OGRLayer *layer = out->CreateLayer("streets", source->GetSpatialRef(), wkbUnknown, nullptr);
            QVERIFY(layer);
            int copied = 0;
            for (auto &feature : *source) {
                OGRFeature row(layer->GetLayerDefn());
                row.SetGeometry(feature->GetGeometryRef());
                QCOMPARE(layer->CreateFeature(&row), OGRERR_NONE);
                ++copied;
            }
            QCOMPARE(copied, 293);
            OGRFeature empty(layer->GetLayerDefn());
            QCOMPARE(layer->CreateFeature(&empty), OGRERR_NONE);
            OGRGeometry *collection = nullptr;
            QCOMPARE(OGRGeometryFactory::createFromWkt("GEOMETRYCOLLECTION(POINT(700000 3700000))", nullptr, &collection), OGRERR_NONE);
            OGRFeature other(layer->GetLayerDefn());
            other.SetGeometryDirectly(collection);
            QCOMPARE(layer->CreateFeature(&other), OGRERR_NONE);
        }
        GridRequest request = mesaRequest();
        request.streets.path = gpkg;
        const GridBuildResult r = GridBuilder::build(request);
        QVERIFY(r.cells == GridBuilder::build(mesaRequest()).cells);
        QCOMPARE(r.statistics.streetFeatures, 293);
        QCOMPARE(r.statistics.streetFeaturesSkipped, 2);
        QCOMPARE(GridStatistics::fromJson(r.statistics.toJson()).streetFeaturesSkipped, 2);
        QCOMPARE(r.warnings.size(), 1);
        QVERIFY2(r.warnings[0].endsWith(QStringLiteral(": 2 of 295 features were skipped: 1 have no geometry (null or empty), 1 have another geometry "
                                                       "type (first: Geometry Collection) (only LineString and MultiLineString are streets)")),
                 qPrintable(r.warnings[0]));
    }

    // West Oakland through the OSM driver: the `lines` layer restricted to highway features. The
    // extract has 66 ways, 31 of them with a highway tag (counted with a plain XML parse of the
    // .osm.bz2); none of them is an area, so all 31 come through the `lines` layer.
    void osmInput()
    {
        const QString osm = TestPaths::sampleData(u"/oakland/West-Oakland.osm.bz2");
        // The zone: the data's own extent, shrunk by a quarter on every side, in EPSG:4326.
        OGREnvelope extent;
        {
            QTemporaryDir dir;
            const QString plain = dir.filePath(QStringLiteral("West-Oakland.osm"));
            gdal::decompressBzip2(osm, plain, QStringLiteral("test"));
            GDALDatasetUniquePtr in(GDALDataset::Open(plain.toUtf8().constData(), GDAL_OF_VECTOR));
            QVERIFY(in);
            OGRLayer *lines = in->GetLayerByName("lines");
            QVERIFY(lines);
            QCOMPARE(lines->GetExtent(&extent, TRUE), OGRERR_NONE);
        }
        const double w = extent.MaxX - extent.MinX, h = extent.MaxY - extent.MinY;
        const double x0 = extent.MinX + w / 4, x1 = extent.MaxX - w / 4, y0 = extent.MinY + h / 4, y1 = extent.MaxY - h / 4;
        GridRequest request;
        request.streets.path = osm;
        request.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp"); // far away: all dropped
        request.zone.wkt = QStringLiteral("POLYGON((%1 %2, %3 %2, %3 %4, %1 %4, %1 %2))")
                               .arg(x0, 0, 'g', 17).arg(y0, 0, 'g', 17).arg(x1, 0, 'g', 17).arg(y1, 0, 'g', 17);
        const GridBuildResult r = GridBuilder::build(request);
        QCOMPARE(r.statistics.streetFeatures, 31);
        QCOMPARE(r.epsg, 32610); // lon -122.3: UTM zone floor(57.7 / 6) + 1 = 10, north
        QVERIFY(r.cells.size() > 0);
        QVERIFY(r.statistics.zoneNodes > 0);
        QVERIFY(r.statistics.edges > 0);
        QCOMPARE(r.statistics.crimesKept, 0);
        QCOMPARE(r.statistics.crimesDroppedTooFar, 287);
        QCOMPARE(r.warnings.size(), 1);
    }

    // The road-type filter on the same extract: the ways' highway values counted here with a plain
    // XML parse, and each excluded kind's ways gone from the streets, counted in the statistics.
    void osmRoadTypeFilter_data()
    {
        QTest::addColumn<QStringList>("excluded");
        QTest::addColumn<QStringList>("highwayValues"); // the values of those kinds, per the README
        QTest::newRow("none") << QStringList{} << QStringList{};
        QTest::newRow("footways") << QStringList{QStringLiteral("footway")} << QStringList{"footway", "path", "pedestrian"};
        QTest::newRow("service and footways") << QStringList{QStringLiteral("service"), QStringLiteral("footway")}
                                              << QStringList{"service", "footway", "path", "pedestrian"};
        QTest::newRow("cycleways, steps, platforms") << QStringList{QStringLiteral("cycleway"), QStringLiteral("steps"), QStringLiteral("platform")}
                                                     << QStringList{"cycleway", "steps", "platform"};
    }

    void osmRoadTypeFilter()
    {
        QFETCH(QStringList, excluded);
        QFETCH(QStringList, highwayValues);
        const QString osm = TestPaths::sampleData(u"/oakland/West-Oakland.osm.bz2");
        QTemporaryDir dir;
        const QString plain = dir.filePath(QStringLiteral("West-Oakland.osm"));
        gdal::decompressBzip2(osm, plain, QStringLiteral("test"));
        QFile file(plain);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&file);
        int ways = 0, dropped = 0;
        bool inWay = false;
        while (!xml.atEnd()) {
            xml.readNext();
            if (xml.isStartElement() && xml.name() == QLatin1String("way"))
                inWay = true;
            else if (xml.isEndElement() && xml.name() == QLatin1String("way"))
                inWay = false;
            else if (inWay && xml.isStartElement() && xml.name() == QLatin1String("tag") && xml.attributes().value(QLatin1String("k")) == QLatin1String("highway")) {
                ++ways;
                dropped += highwayValues.contains(xml.attributes().value(QLatin1String("v")).toString()) ? 1 : 0;
            }
        }
        QVERIFY(!xml.hasError());
        QCOMPARE(ways, 31);
        GridRequest request;
        request.streets.path = osm;
        request.streets.excludedRoadTypes = excluded;
        request.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp");
        request.zone.wkt = QStringLiteral("POLYGON((-122.31 37.80, -122.27 37.80, -122.27 37.83, -122.31 37.83, -122.31 37.80))");
        const GridBuildResult r = GridBuilder::build(request);
        QCOMPARE(r.statistics.streetFeatures, ways - dropped);
        QCOMPARE(r.statistics.streetFeaturesExcludedByRoadType, dropped);
        excluded.sort();
        QStringList recorded = r.statistics.excludedRoadTypes;
        recorded.sort();
        QCOMPARE(recorded, excluded);
        // The statistics JSON carries the choice, and the request's JSON keeps it.
        const QJsonObject stats = r.statistics.toJson();
        QCOMPARE(stats.value(QStringLiteral("street_features_excluded_by_road_type")).toInt(), dropped);
        QCOMPARE(GridRequest::fromJson(request.toJson()).streets.excludedRoadTypes.size(), excluded.size());
    }

    // A layer without a highway field keeps every line and says why.
    void roadTypeFilterWithoutHighwayField()
    {
        GridRequest request;
        request.streets.path = TestPaths::sampleData(u"/mesa/streets.shp");
        request.streets.excludedRoadTypes = {QStringLiteral("footway")};
        request.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp");
        request.zone.path = TestPaths::resources(u"/samples/mesa/zone.geojson");
        const GridBuildResult r = GridBuilder::build(request);
        QCOMPARE(r.statistics.streetFeatures, 293);
        QCOMPARE(r.statistics.streetFeaturesExcludedByRoadType, 0);
        QVERIFY(std::any_of(r.warnings.begin(), r.warnings.end(),
                            [](const QString &w) { return w.contains(QStringLiteral("no \"highway\" field")) && w.contains(QStringLiteral("footway")); }));
        // A name that is no road type is refused, naming the field.
        QJsonObject json = request.toJson();
        QJsonObject streets = json.value(QStringLiteral("streets")).toObject();
        streets.insert(QStringLiteral("exclude_road_types"), QJsonArray{QStringLiteral("tram")});
        json.insert(QStringLiteral("streets"), streets);
        QVERIFY_THROWS_EXCEPTION(PatrolError, GridRequest::fromJson(json));
        try {
            GridRequest::fromJson(json);
        } catch (const PatrolError &e) {
            QVERIFY2(e.message().contains(QStringLiteral("streets.exclude_road_types")) && e.message().contains(QStringLiteral("unknown road type \"tram\"")),
                     qPrintable(e.message()));
        }
    }
};

QTEST_GUILESS_MAIN(TestGridMesa)
#include "TestGridMesa.moc"
