// The route export of the replay: GeoJSON, GPX and GeoPackage written for a greedy Mesa
// episode and read back with GDAL: one feature per patrol, T + 1 vertices, first and last vertices
// at the cell centres transformed to lon/lat here (independently of RouteExport), and the per-step
// times (10 minutes a step from the shift start).

#include "MesaSample.h"
#include "PatrolError.h"
#include "env/EvaluationRunner.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "eval/RouteExport.h"
#include "eval/StreetPath.h"
#include "grid/GridBuilder.h"
#include "TestPaths.h"

#include <QDir>
#include <QFile>
#include <QTemporaryDir>
#include <QTimeZone>
#include <QTest>

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

using namespace patrol;

class TestRouteExport : public QObject
{
    Q_OBJECT
private Q_SLOTS:
    void initTestCase();
    void geoJson_data();
    void geoJson();
    void gpx();
    void geoPackage();
    void errors();
    void followsTheStreets();

private:
    // Lon/lat of a node's cell centre, by GDAL here.
    QPointF lonLat(int node) const;
    void checkLine(const OGRLineString &line, int patrol) const;
    QDateTime time(int t) const { return m_settings.shiftStart.addSecs(600LL * t); }

    std::shared_ptr<const PatrolGraph> m_graph;
    std::unique_ptr<EpisodeReplay> m_replay;
    RouteExportSettings m_settings;
    std::vector<StreetFeature> m_streets; // Mesa's, in the working CRS
    QTemporaryDir m_dir;
};

void TestRouteExport::initTestCase()
{
    GDALAllRegister();
    if (!QFile::exists(TestPaths::sampleData(u"/mesa/streets.shp")))
        QFAIL("sample data missing: run scripts/setup.sh");
    GridRequest request = patrol::test::mesaSampleRequest();
    const GridBuildResult result = GridBuilder::build(request);
    m_graph = std::make_shared<const PatrolGraph>(result.cells);
    m_streets = result.streets;
    EvaluationRequest eval;
    eval.scenario.agents = 3;
    eval.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    eval.scenario.start = StartMode::Random;
    eval.episodes = 1;
    eval.seed = 6;
    eval.routes = RouteKind::StartAndPostStep;
    GreedyPolicy greedy;
    const EvaluationResult r = EvaluationRunner::run(*m_graph, eval, greedy);
    m_replay = std::make_unique<EpisodeReplay>(m_graph, r.scenario, r.runs[0], r.routes);
    m_settings.epsg = result.epsg;
    m_settings.cellSize = result.cellSize;
    // 08:00 in Stockholm (UTC+1 in December): 07:00 UTC.
    m_settings.shiftStart = QDateTime(QDate(2026, 12, 17), QTime(8, 0), QTimeZone("Europe/Stockholm"));
    QCOMPARE(m_settings.shiftStart.toUTC(), QDateTime(QDate(2026, 12, 17), QTime(7, 0), Qt::UTC));
    QCOMPARE(m_settings.epsg, 32612); // Mesa: WGS 84 / UTM 12 N
    // The patrols must move, or first == last would prove little.
    QVERIFY(m_replay->node(0, 0) != m_replay->node(50, 0));
    QVERIFY(m_dir.isValid());
}

namespace {

// EPSG to EPSG in the traditional GIS axis order, by GDAL here.
std::unique_ptr<OGRCoordinateTransformation> transformation(int from, int to)
{
    OGRSpatialReference a, b;
    a.importFromEPSG(from);
    b.importFromEPSG(to);
    a.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    b.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    return std::unique_ptr<OGRCoordinateTransformation>(OGRCreateCoordinateTransformation(&a, &b));
}

} // namespace

QPointF TestRouteExport::lonLat(int node) const
{
    const auto ct = transformation(m_settings.epsg, 4326);
    double x = (m_graph->col(node) + 0.5) * 50.0, y = (m_graph->row(node) + 0.5) * 50.0;
    ct->Transform(1, &x, &y);
    return {x, y};
}

void TestRouteExport::checkLine(const OGRLineString &line, int patrol) const
{
    QCOMPARE(line.getNumPoints(), 51); // T + 1: the start, then 50 steps
    const QPointF first = lonLat(m_replay->node(0, patrol)), last = lonLat(m_replay->node(50, patrol));
    // Mesa is near (−111.8°, 33.4°).
    QVERIFY(first.x() < -111 && first.x() > -113 && first.y() > 33 && first.y() < 34);
    QVERIFY2(std::abs(line.getX(0) - first.x()) < 1e-7 && std::abs(line.getY(0) - first.y()) < 1e-7,
             qPrintable(QStringLiteral("%1 %2 vs %3 %4").arg(line.getX(0), 0, 'f', 9).arg(line.getY(0), 0, 'f', 9).arg(first.x(), 0, 'f', 9).arg(first.y(), 0, 'f', 9)));
    QVERIFY(std::abs(line.getX(50) - last.x()) < 1e-7 && std::abs(line.getY(50) - last.y()) < 1e-7);
}

namespace {

QDateTime fieldTime(OGRFeature &f, const char *name)
{
    int y, mo, d, h, mi, tz;
    float s;
    if (!f.GetFieldAsDateTime(f.GetFieldIndex(name), &y, &mo, &d, &h, &mi, &s, &tz))
        return {};
    QDateTime t(QDate(y, mo, d), QTime(h, mi, static_cast<int>(s)), Qt::UTC);
    if (tz > 1 && tz != 100)
        t = t.addSecs(-(tz - 100) * 15 * 60);
    return t;
}

} // namespace

void TestRouteExport::geoJson_data()
{
    QTest::addColumn<QByteArray>("zone");
    QTest::addColumn<QDate>("date");
    QTest::addColumn<QStringList>("times"); // t = 0, 12 (+2 h), 50 (+8 h 20 min), as wall clock with offset
    QTest::newRow("UTC") << QByteArray("UTC") << QDate(2026, 12, 17)
                         << QStringList{"2026-12-17T08:00:00Z", "2026-12-17T10:00:00Z", "2026-12-17T16:20:00Z"};
    // Stockholm is UTC+1 in winter, UTC+2 in summer; Phoenix (Mesa) keeps UTC-7 all year.
    QTest::newRow("Stockholm, winter") << QByteArray("Europe/Stockholm") << QDate(2026, 12, 17)
                                       << QStringList{"2026-12-17T08:00:00+01:00", "2026-12-17T10:00:00+01:00", "2026-12-17T16:20:00+01:00"};
    QTest::newRow("Stockholm, summer") << QByteArray("Europe/Stockholm") << QDate(2026, 7, 1)
                                       << QStringList{"2026-07-01T08:00:00+02:00", "2026-07-01T10:00:00+02:00", "2026-07-01T16:20:00+02:00"};
    QTest::newRow("Phoenix") << QByteArray("America/Phoenix") << QDate(2026, 7, 1)
                             << QStringList{"2026-07-01T08:00:00-07:00", "2026-07-01T10:00:00-07:00", "2026-07-01T16:20:00-07:00"};
}

void TestRouteExport::geoJson()
{
    QFETCH(QByteArray, zone);
    QFETCH(QDate, date);
    QFETCH(QStringList, times);
    RouteExportSettings settings = m_settings;
    settings.shiftStart = QDateTime(date, QTime(8, 0), QTimeZone(zone));
    QVERIFY(settings.shiftStart.isValid());
    const QString path = m_dir.filePath(QStringLiteral("routes.geojson"));
    RouteExport::write(*m_replay, settings, path);
    QVERIFY(QDir(m_dir.path()).entryList(QStringList() << QStringLiteral("*partial*"), QDir::Files | QDir::Hidden).isEmpty());
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR));
    QVERIFY(ds);
    QCOMPARE(ds->GetLayerCount(), 1);
    OGRLayer *layer = ds->GetLayer(0);
    QCOMPARE(layer->GetFeatureCount(), 3);
    int patrol = 0;
    for (auto &f : *layer) {
        // Patrols are numbered from 1 for people.
        QCOMPARE(f->GetFieldAsInteger("patrol"), patrol + 1);
        QCOMPARE(QString::fromUtf8(f->GetFieldAsString("name")), QStringLiteral("Patrol %1").arg(patrol + 1));
        QVERIFY(wkbFlatten(f->GetGeometryRef()->getGeometryType()) == wkbLineString);
        checkLine(*f->GetGeometryRef()->toLineString(), patrol);
        char **coordTimes = f->GetFieldAsStringList("coordTimes");
        QCOMPARE(CSLCount(coordTimes), 51);
        QCOMPARE(QString::fromUtf8(coordTimes[0]), times[0]);
        QCOMPARE(QString::fromUtf8(coordTimes[12]), times[1]);
        QCOMPARE(QString::fromUtf8(coordTimes[50]), times[2]);
        int count = 0;
        const int *nodes = f->GetFieldAsIntegerList("nodes", &count);
        QCOMPARE(count, 51);
        for (int t = 0; t <= 50; ++t)
            QCOMPARE(nodes[t], m_replay->node(t, patrol));
        ++patrol;
    }
    QCOMPARE(patrol, 3);
    // As written (GDAL's reader would turn them into its own date-time format).
    QFile raw(path);
    QVERIFY(raw.open(QIODevice::ReadOnly));
    const QByteArray text = raw.readAll();
    QCOMPARE(text.count(QStringLiteral("\"start_time\": \"%1\"").arg(times[0]).toUtf8()), 3);
    QCOMPARE(text.count(QStringLiteral("\"end_time\": \"%1\"").arg(times[2]).toUtf8()), 3);
}

void TestRouteExport::gpx()
{
    const QString path = m_dir.filePath(QStringLiteral("routes.gpx"));
    RouteExport::write(*m_replay, m_settings, path);
    QFile raw(path);
    QVERIFY(raw.open(QIODevice::ReadOnly));
    const QByteArray text = raw.readAll();
    QCOMPARE(text.count("<trk>"), 3);
    QCOMPARE(text.count("<trkpt "), 3 * 51);
    QVERIFY(text.contains("<time>2026-12-17T08:00:00+01:00</time>"));
    QVERIFY(text.contains("<name>Patrol 1</name>"));
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR));
    QVERIFY(ds);
    OGRLayer *tracks = ds->GetLayerByName("tracks");
    QVERIFY(tracks);
    QCOMPARE(tracks->GetFeatureCount(), 3);
    int patrol = 0;
    for (auto &f : *tracks) {
        const OGRMultiLineString *multi = f->GetGeometryRef()->toMultiLineString();
        QCOMPARE(multi->getNumGeometries(), 1);
        checkLine(*multi->getGeometryRef(0), patrol);
        ++patrol;
    }
    OGRLayer *points = ds->GetLayerByName("track_points");
    QVERIFY(points);
    QCOMPARE(points->GetFeatureCount(), 3 * 51);
    int k = 0;
    for (auto &f : *points) {
        const int i = k / 51, t = k % 51;
        QCOMPARE(f->GetFieldAsInteger("track_fid"), i);
        QCOMPARE(f->GetFieldAsInteger("track_seg_point_id"), t);
        QCOMPARE(fieldTime(*f, "time"), time(t));
        ++k;
    }
}

void TestRouteExport::geoPackage()
{
    const QString path = m_dir.filePath(QStringLiteral("routes.gpkg"));
    RouteExport::write(*m_replay, m_settings, path);
    GDALDatasetUniquePtr ds(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR));
    QVERIFY(ds);
    OGRLayer *routes = ds->GetLayerByName("routes");
    QVERIFY(routes);
    QCOMPARE(routes->GetFeatureCount(), 3);
    const OGRSpatialReference *srs = routes->GetSpatialRef();
    QVERIFY(srs);
    QCOMPARE(QString::fromUtf8(srs->GetAuthorityCode(nullptr)), QStringLiteral("4326"));
    int patrol = 0;
    for (auto &f : *routes) {
        checkLine(*f->GetGeometryRef()->toLineString(), patrol);
        QCOMPARE(f->GetFieldAsInteger("patrol"), patrol + 1);
        // Stored in UTC, as GeoPackage requires: 08:00 in Stockholm is 07:00Z.
        QCOMPARE(QString::fromUtf8(f->GetFieldAsString("start_time")), QStringLiteral("2026/12/17 07:00:00+00"));
        QCOMPARE(fieldTime(*f, "start_time"), time(0));
        QCOMPARE(fieldTime(*f, "end_time"), time(50));
        ++patrol;
    }
    OGRLayer *points = ds->GetLayerByName("route_points");
    QVERIFY(points);
    QCOMPARE(points->GetFeatureCount(), 3 * 51);
    for (auto &f : *points) {
        const int i = f->GetFieldAsInteger("patrol") - 1, t = f->GetFieldAsInteger("step");
        QCOMPARE(f->GetFieldAsInteger("node"), m_replay->node(t, i));
        QCOMPARE(f->GetFieldAsInteger("minutes"), 10 * t);
        QCOMPARE(fieldTime(*f, "time"), time(t));
        const OGRPoint *p = f->GetGeometryRef()->toPoint();
        const QPointF expected = lonLat(m_replay->node(t, i));
        QVERIFY(std::abs(p->getX() - expected.x()) < 1e-9 && std::abs(p->getY() - expected.y()) < 1e-9);
    }
}

void TestRouteExport::errors()
{
    QVERIFY_THROWS_EXCEPTION(PatrolError, RouteExport::write(*m_replay, m_settings, m_dir.filePath(QStringLiteral("routes.kml"))));
    try {
        RouteExport::write(*m_replay, m_settings, m_dir.filePath(QStringLiteral("missing/routes.gpx")));
        QFAIL("a missing folder was accepted");
    } catch (const PatrolError &e) {
        QVERIFY2(e.message().contains(QStringLiteral("does not exist")), qPrintable(e.message()));
    }
    QVERIFY(!QFile::exists(m_dir.filePath(QStringLiteral("routes.kml"))));
}

namespace {

// Distance from p to the nearest street segment, metres.
double distanceToStreets(QPointF p, const std::vector<StreetFeature> &streets)
{
    double best = std::numeric_limits<double>::infinity();
    for (const StreetFeature &street : streets)
        for (const auto &part : street.parts)
            for (size_t i = 1; i < part.size(); ++i) {
                const QPointF a = part[i - 1], b = part[i], ab = b - a;
                const double len2 = QPointF::dotProduct(ab, ab);
                const double t = len2 > 0 ? std::clamp(QPointF::dotProduct(p - a, ab) / len2, 0.0, 1.0) : 0.0;
                const QPointF q = a + t * ab;
                best = std::min(best, std::hypot(p.x() - q.x(), p.y() - q.y()));
            }
    return best;
}

} // namespace

void TestRouteExport::followsTheStreets()
{
    const StreetPath streets(m_streets, m_settings.cellSize);
    RouteExportSettings settings = m_settings;
    settings.streets = &streets;
    const std::vector<RouteLine> lines = RouteExport::routeLines(*m_replay, settings);
    QCOMPARE(lines.size(), size_t(3));
    // Back to UTM 12 N here, to check against the cells and the streets in metres.
    const auto back = transformation(4326, m_settings.epsg);
    int extra = 0, onStreets = 0, vertices = 0;
    for (int patrol = 0; patrol < 3; ++patrol) {
        const RouteLine &line = lines[size_t(patrol)];
        QCOMPARE(line.stepVertex.size(), size_t(51));
        QCOMPARE(line.steps.size(), line.lonLat.size());
        extra += int(line.lonLat.size()) - 51;
        for (size_t v = 1; v < line.steps.size(); ++v)
            QVERIFY(line.steps[v] >= line.steps[v - 1]);
        for (size_t v = 0; v < line.lonLat.size(); ++v) {
            double x = line.lonLat[v].x(), y = line.lonLat[v].y();
            QVERIFY(back->Transform(1, &x, &y));
            ++vertices;
            onStreets += distanceToStreets(QPointF(x, y), m_streets) < 0.01;
        }
        // Each step's position lies in (or on the edge of) its own cell.
        for (int t = 0; t <= 50; ++t) {
            const int v = line.stepVertex[size_t(t)];
            QCOMPARE(line.steps[size_t(v)], double(t));
            double x = line.lonLat[size_t(v)].x(), y = line.lonLat[size_t(v)].y();
            QVERIFY(back->Transform(1, &x, &y));
            const int node = m_replay->node(t, patrol);
            const double x0 = m_graph->col(node) * 50.0, y0 = m_graph->row(node) * 50.0;
            QVERIFY2(x >= x0 - 0.01 && x <= x0 + 50.01 && y >= y0 - 0.01 && y <= y0 + 50.01,
                     qPrintable(QStringLiteral("patrol %1 t=%2: (%3, %4) outside cell x0 %5 y0 %6").arg(patrol).arg(t).arg(x).arg(y).arg(x0).arg(y0)));
        }
    }
    // Every vertex is on a street, where the straight lines' cell centres mostly are not.
    QVERIFY2(onStreets == vertices, qPrintable(QStringLiteral("%1 of %2 on streets").arg(onStreets).arg(vertices)));
    int centresOnStreets = 0;
    for (const RouteLine &line : RouteExport::routeLines(*m_replay, m_settings))
        for (QPointF p : line.lonLat) {
            double x = p.x(), y = p.y();
            QVERIFY(back->Transform(1, &x, &y));
            centresOnStreets += distanceToStreets(QPointF(x, y), m_streets) < 0.01;
        }
    QVERIFY2(centresOnStreets < 3 * 51 / 2, qPrintable(QString::number(centresOnStreets)));
    // Written: one time per vertex, and GPX points for every vertex.
    const QString geojson = m_dir.filePath(QStringLiteral("streets.geojson"));
    RouteExport::write(*m_replay, settings, geojson);
    GDALDatasetUniquePtr ds(GDALDataset::Open(geojson.toUtf8().constData(), GDAL_OF_VECTOR));
    QVERIFY(ds);
    int patrol = 0;
    for (auto &f : *ds->GetLayer(0)) {
        const int points = f->GetGeometryRef()->toLineString()->getNumPoints();
        QCOMPARE(points, int(lines[size_t(patrol)].lonLat.size()));
        QCOMPARE(CSLCount(f->GetFieldAsStringList("coordTimes")), points);
        ++patrol;
    }
    const QString gpx = m_dir.filePath(QStringLiteral("streets.gpx"));
    RouteExport::write(*m_replay, settings, gpx);
    QFile raw(gpx);
    QVERIFY(raw.open(QIODevice::ReadOnly));
    QCOMPARE(raw.readAll().count("<trkpt "), qsizetype(3 * 51 + extra));
}

QTEST_GUILESS_MAIN(TestRouteExport)
#include "TestRouteExport.moc"
