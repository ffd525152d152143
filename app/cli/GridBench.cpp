#include "GridBench.h"

#include "DataPaths.h"

#include "PatrolError.h"
#include "grid/GridBuilder.h"
#include "synth/SyntheticCity.h"

#include <QElapsedTimer>
#include <QFile>
#include <QJsonDocument>
#include <QJsonObject>
#include <QTemporaryDir>
#include <QTextStream>

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cstdio>
#include <random>
#include <sys/resource.h>

namespace patrol::cli {

namespace {

// The benchmark's synthetic city is written like any data file: a feature that is not stored stops it.
void createFeature(OGRLayer *layer, OGRFeature &feature)
{
    if (layer->CreateFeature(&feature) != OGRERR_NONE)
        throw PatrolError(QStringLiteral("bench: cannot write a feature to the layer %1").arg(QString::fromUtf8(layer->GetName())));
}

double peakRssMiB()
{
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return static_cast<double>(usage.ru_maxrss) / 1024.0; // ru_maxrss is in KiB on Linux
}

struct Timing
{
    double best = 0.0;
    double median = 0.0;
    GridStatistics statistics;
};

Timing timeBuild(const GridRequest &request, int repeats)
{
    std::vector<double> seconds;
    Timing t;
    for (int i = 0; i < repeats; ++i) {
        QElapsedTimer timer;
        timer.start();
        const GridBuildResult r = GridBuilder::build(request);
        seconds.push_back(static_cast<double>(timer.nsecsElapsed()) * 1e-9);
        t.statistics = r.statistics;
    }
    std::sort(seconds.begin(), seconds.end());
    t.best = seconds.front();
    t.median = seconds[seconds.size() / 2];
    return t;
}

// A synthetic city in EPSG:32612: a 101 x 101 lattice of jittered junctions 122.47 m apart
// (12.25 km square, 150 km²), joined east-west and north-south: 20,200 street segments in features
// of up to 4 segments; 20,000 uniformly placed crimes; a zone octagon 300 m inside the square.
void writeSyntheticCity(const QString &folder, GridRequest &request)
{
    GDALAllRegister();
    const int n = 101;
    const double side = 12247.45;
    const double spacing = side / (n - 1);
    const double x0 = 400000.0, y0 = 3700000.0;
    std::mt19937_64 random(20240614);
    std::uniform_real_distribution<double> jitter(-25.0, 25.0);
    std::vector<double> jx(n * n), jy(n * n);
    for (int i = 0; i < n * n; ++i) {
        jx[i] = x0 + (i % n) * spacing + jitter(random);
        jy[i] = y0 + (i / n) * spacing + jitter(random);
    }
    OGRSpatialReference srs;
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    srs.importFromEPSG(32612);
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName("GPKG");
    const QString path = folder + QStringLiteral("/synthetic.gpkg");
    GDALDatasetUniquePtr ds(driver->Create(path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
    if (!ds)
        throw PatrolError(QStringLiteral("bench: cannot create %1").arg(path));
    ds->StartTransaction();
    OGRLayer *streets = ds->CreateLayer("streets", &srs, wkbLineString, nullptr);
    int segments = 0;
    const auto addStreet = [&](const std::vector<int> &junctions) {
        OGRFeature f(streets->GetLayerDefn());
        OGRLineString line;
        for (int j : junctions)
            line.addPoint(jx[j], jy[j]);
        f.SetGeometry(&line);
        createFeature(streets, f);
        segments += static_cast<int>(junctions.size()) - 1;
    };
    for (int r = 0; r < n; ++r) {
        for (int c = 0; c + 1 < n; c += 4) {
            std::vector<int> eastWest, northSouth;
            for (int k = c; k <= std::min(c + 4, n - 1); ++k) {
                eastWest.push_back(r * n + k);
                northSouth.push_back(k * n + r);
            }
            addStreet(eastWest);
            addStreet(northSouth);
        }
    }
    OGRLayer *crimes = ds->CreateLayer("crimes", &srs, wkbPoint, nullptr);
    std::uniform_real_distribution<double> ux(x0, x0 + side), uy(y0, y0 + side);
    for (int i = 0; i < 20000; ++i) {
        OGRFeature f(crimes->GetLayerDefn());
        OGRPoint p(ux(random), uy(random));
        f.SetGeometry(&p);
        createFeature(crimes, f);
    }
    OGRLayer *zone = ds->CreateLayer("zone", &srs, wkbPolygon, nullptr);
    {
        const double a = 300.0, b = side - 300.0, cut = 1500.0;
        OGRLinearRing ring;
        for (const auto &[u, v] : std::vector<std::pair<double, double>>{{a + cut, a}, {b - cut, a}, {b, a + cut}, {b, b - cut},
                                                                          {b - cut, b}, {a + cut, b}, {a, b - cut}, {a, a + cut}})
            ring.addPoint(x0 + u, y0 + v);
        ring.closeRings();
        OGRPolygon polygon;
        polygon.addRing(&ring);
        OGRFeature f(zone->GetLayerDefn());
        f.SetGeometry(&polygon);
        createFeature(zone, f);
    }
    ds->CommitTransaction();
    (void)segments;
    request.streets.path = path;
    request.streets.layer = QStringLiteral("streets");
    request.crimes.path = path;
    request.crimes.layer = QStringLiteral("crimes");
    request.zone.path = path;
    request.zone.layer = QStringLiteral("zone");
}

int runGridBench(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    bool json = false;
    int repeats = 5;
    QString mesa = DataPaths::sampleDataDir();
    for (int i = 0; i < arguments.size(); ++i) {
        const QString &a = arguments.at(i);
        if (a == QLatin1String("--json")) {
            json = true;
        } else if (a == QLatin1String("--repeat") && i + 1 < arguments.size()) {
            repeats = std::max(1, arguments.at(++i).toInt());
        } else if (a == QLatin1String("--mesa") && i + 1 < arguments.size()) {
            mesa = arguments.at(++i);
        } else if (a == QLatin1String("--help") || a == QLatin1String("-h")) {
            out << "Usage: patrol bench grid [--repeat N] [--mesa DIR] [--json]\n\n"
                   "Times GridBuilder::build on the Mesa sample (DIR/streets.shp, DIR/crimes.shp and the bundled\n"
                   "zone; default DIR: share/patrolstudio/samples/mesa beside the program) and on a synthetic city of\n"
                   "20,200 street segments over 150 km² with 20,000 crimes (fixed seed), N times each\n"
                   "(default 5), and on the synthetic city generator's large preset (patrol synth --preset large);\n"
                   "prints the best and median wall time and the peak RSS of the process.\n"
                   "  --json   print the figures as one JSON object\n";
            return 0;
        } else {
            err << "patrol bench grid: unknown option \"" << a << "\"\n";
            return 2;
        }
    }
    try {
        QJsonObject figures;
        GridRequest mesaRequest;
        mesaRequest.streets.path = mesa + QStringLiteral("/streets.shp");
        mesaRequest.crimes.path = mesa + QStringLiteral("/crimes.shp");
        mesaRequest.zone.path = DataPaths::sampleDataDir() + QStringLiteral("/zone.geojson");
        if (QFile::exists(mesaRequest.streets.path)) {
            const Timing first = timeBuild(mesaRequest, 1); // includes driver registration and the PROJ database
            const Timing t = timeBuild(mesaRequest, repeats);
            figures.insert(QStringLiteral("mesa_first_s"), first.best);
            figures.insert(QStringLiteral("mesa_best_s"), t.best);
            figures.insert(QStringLiteral("mesa_median_s"), t.median);
            figures.insert(QStringLiteral("mesa_nodes"), t.statistics.keptNodes);
            if (!json)
                out << QStringLiteral("mesa       %1 nodes  best %2 s  median %3 s  (first build in the process %4 s)\n")
                           .arg(t.statistics.keptNodes).arg(t.best, 0, 'f', 4).arg(t.median, 0, 'f', 4).arg(first.best, 0, 'f', 4);
        } else {
            err << "patrol bench grid: " << mesaRequest.streets.path << " not found (run scripts/setup.sh); skipping Mesa\n";
        }
        const double rssBefore = peakRssMiB();
        QTemporaryDir dir;
        GridRequest synthetic;
        writeSyntheticCity(dir.path(), synthetic);
        const Timing t = timeBuild(synthetic, std::max(1, std::min(repeats, 3)));
        const double rss = peakRssMiB();
        const GridStatistics &s = t.statistics;
        figures.insert(QStringLiteral("synthetic_best_s"), t.best);
        figures.insert(QStringLiteral("synthetic_median_s"), t.median);
        figures.insert(QStringLiteral("synthetic_segments"), s.streetSegments);
        figures.insert(QStringLiteral("synthetic_walkable_cells"), s.walkableCells);
        figures.insert(QStringLiteral("synthetic_nodes"), s.keptNodes);
        const int boxCells = (s.boxRowMax - s.boxRowMin + 1) * (s.boxColMax - s.boxColMin + 1);
        figures.insert(QStringLiteral("synthetic_box_cells"), boxCells);
        figures.insert(QStringLiteral("synthetic_edges"), s.edges);
        figures.insert(QStringLiteral("synthetic_zone_km2"), s.zoneAreaKm2);
        figures.insert(QStringLiteral("peak_rss_mib"), rss);
        figures.insert(QStringLiteral("peak_rss_before_synthetic_mib"), rssBefore);
        // The synthetic city generator's large preset (the studio's latency tests use it).
        const SyntheticCityResult large = SyntheticCity::generate(SyntheticCityConfig::large(), dir.filePath(QStringLiteral("large.gpkg")));
        const Timing tl = timeBuild(large.gridRequest(), std::max(1, std::min(repeats, 3)));
        const GridStatistics &sl = tl.statistics;
        const int largeBox = (sl.boxRowMax - sl.boxRowMin + 1) * (sl.boxColMax - sl.boxColMin + 1);
        figures.insert(QStringLiteral("synth_large_best_s"), tl.best);
        figures.insert(QStringLiteral("synth_large_median_s"), tl.median);
        figures.insert(QStringLiteral("synth_large_box_cells"), largeBox);
        figures.insert(QStringLiteral("synth_large_nodes"), sl.keptNodes);
        figures.insert(QStringLiteral("synth_large_edges"), sl.edges);
        figures.insert(QStringLiteral("peak_rss_after_synth_large_mib"), peakRssMiB());
        if (json) {
            out << QJsonDocument(figures).toJson(QJsonDocument::Compact) << "\n";
        } else {
            out << QStringLiteral("synthetic  %1 segments, box %2 cells, %3 walkable cells, %4 nodes, %5 edges, zone %6 km²\n")
                       .arg(s.streetSegments).arg(boxCells).arg(s.walkableCells).arg(s.keptNodes).arg(s.edges).arg(s.zoneAreaKm2, 0, 'f', 1);
            out << QStringLiteral("           best %1 s  median %2 s\n").arg(t.best, 0, 'f', 3).arg(t.median, 0, 'f', 3);
            out << QStringLiteral("peak RSS   %1 MiB (before the synthetic city: %2 MiB)\n").arg(rss, 0, 'f', 1).arg(rssBefore, 0, 'f', 1);
            out << QStringLiteral("synth large  %1 segments, box %2 cells, %3 nodes, %4 edges (SyntheticCityConfig::large())\n")
                       .arg(sl.streetSegments).arg(largeBox).arg(sl.keptNodes).arg(sl.edges);
            out << QStringLiteral("           best %1 s  median %2 s  (peak RSS %3 MiB)\n").arg(tl.best, 0, 'f', 3).arg(tl.median, 0, 'f', 3).arg(peakRssMiB(), 0, 'f', 1);
        }
        return 0;
    } catch (const PatrolError &e) {
        err << "patrol bench grid: " << e.message() << "\n";
        return 1;
    }
}

} // namespace

BenchmarkEntry gridBenchmark()
{
    return {QStringLiteral("grid"), QStringLiteral("Grid building: Mesa and a synthetic 150 km² city"), &runGridBench};
}

} // namespace patrol::cli
