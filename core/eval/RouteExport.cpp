#include "RouteExport.h"

#include "StreetPath.h"

#include "PatrolError.h"
#include "env/PatrolGraph.h"
#include "eval/EpisodeReplay.h"
#include "grid/GdalSupport.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QLineF>

#include <cmath>


#include "PartialFile.h"

namespace patrol {

namespace {

// The wall-clock time where the shift happens, with its UTC offset: "2026-12-17T08:00:00+01:00" is
// 08:00 in Stockholm whatever the reader's own time zone ("Z" when the shift is given in UTC).
QString isoLocal(const QDateTime &time)
{
    return time.toOffsetFromUtc(time.offsetFromUtc()).toString(Qt::ISODate);
}

// OGR's time-zone flag: 100 is UTC, each step of 1 is 15 minutes east of it.
void setDateTime(OGRFeature &feature, const char *field, const QDateTime &time, bool utc)
{
    const int offset = utc ? 0 : time.offsetFromUtc();
    const QDateTime shown = time.toOffsetFromUtc(offset);
    const QDate d = shown.date();
    const QTime t = shown.time();
    feature.SetField(field, d.year(), d.month(), d.day(), t.hour(), t.minute(), static_cast<float>(t.second()), 100 + offset / 900);
}

// Patrols are numbered from 1 for people, as in the studio and the report.
int patrolNumber(int index)
{
    return index + 1;
}

QByteArray patrolName(int index)
{
    return QStringLiteral("Patrol %1").arg(patrolNumber(index)).toUtf8();
}

const char *driverName(RouteExport::Format format)
{
    switch (format) {
    case RouteExport::Format::GeoJson:
        return "GeoJSON";
    case RouteExport::Format::Gpx:
        return "GPX";
    case RouteExport::Format::GeoPackage:
        return "GPKG";
    }
    return "";
}

QString suffixOf(RouteExport::Format format)
{
    switch (format) {
    case RouteExport::Format::GeoJson:
        return QStringLiteral("geojson");
    case RouteExport::Format::Gpx:
        return QStringLiteral("gpx");
    case RouteExport::Format::GeoPackage:
        return QStringLiteral("gpkg");
    }
    return {};
}

struct Writer
{
    const EpisodeReplay &replay;
    const RouteExportSettings &settings;
    const QString &path;
    std::vector<RouteLine> routes;

    [[noreturn]] void fail(const QString &what) const
    {
        throw PatrolError(QStringLiteral("%1: cannot write the routes: %2 (%3)").arg(path, what, QString::fromUtf8(CPLGetLastErrorMsg())));
    }

    OGRLayer *layer(GDALDataset &dataset, const char *name, OGRwkbGeometryType type, OGRSpatialReference *srs, char **options = nullptr) const
    {
        OGRLayer *l = dataset.CreateLayer(name, srs, type, options);
        if (!l)
            fail(QStringLiteral("layer %1").arg(QLatin1String(name)));
        return l;
    }

    void field(OGRLayer *l, const char *name, OGRFieldType type) const
    {
        OGRFieldDefn f(name, type);
        if (l->CreateField(&f) != OGRERR_NONE)
            fail(QStringLiteral("field %1").arg(QLatin1String(name)));
    }

    void create(OGRLayer *l, OGRFeature &feature) const
    {
        if (l->CreateFeature(&feature) != OGRERR_NONE)
            fail(QStringLiteral("feature"));
    }

    OGRLineString line(int patrol) const
    {
        OGRLineString ls;
        for (const QPointF &p : routes[static_cast<size_t>(patrol)].lonLat)
            ls.addPoint(p.x(), p.y());
        return ls;
    }

    void writeGeoJson(GDALDataset &dataset, OGRSpatialReference *wgs84) const
    {
        char **options = nullptr;
        options = CSLSetNameValue(options, "RFC7946", "YES");
        options = CSLSetNameValue(options, "COORDINATE_PRECISION", "8");
        OGRLayer *l = layer(dataset, "routes", wkbLineString, wgs84, options);
        CSLDestroy(options);
        field(l, "patrol", OFTInteger);
        field(l, "name", OFTString);
        field(l, "start_time", OFTString);
        field(l, "end_time", OFTString);
        field(l, "coordTimes", OFTStringList);
        field(l, "steps", OFTIntegerList);
        field(l, "nodes", OFTIntegerList);
        const int frames = replay.frameCount();
        for (int i = 0; i < replay.agents(); ++i) {
            OGRFeature feature(l->GetLayerDefn());
            feature.SetField("patrol", patrolNumber(i));
            feature.SetField("name", patrolName(i).constData());
            feature.SetField("start_time", isoLocal(RouteExport::stepTime(settings, 0)).toUtf8().constData());
            feature.SetField("end_time", isoLocal(RouteExport::stepTime(settings, frames - 1)).toUtf8().constData());
            CPLStringList times;
            std::vector<int> steps;
            const RouteLine &route = routes[static_cast<size_t>(i)];
            for (size_t v = 0; v < route.lonLat.size(); ++v) {
                times.AddString(isoLocal(RouteExport::stepTime(settings, route.steps[v])).toUtf8().constData());
                steps.push_back(static_cast<int>(std::ceil(route.steps[v])));
            }
            feature.SetField("coordTimes", times.List());
            feature.SetField(feature.GetFieldIndex("steps"), int(steps.size()), steps.data());
            feature.SetField(feature.GetFieldIndex("nodes"), int(route.nodes.size()), route.nodes.data());
            OGRLineString ls = line(i);
            feature.SetGeometry(&ls);
            create(l, feature);
        }
    }

    void writeGpx(GDALDataset &dataset, OGRSpatialReference *wgs84) const
    {
        // Track points with track_fid / track_seg_id become <trk><trkseg><trkpt><time>.
        OGRLayer *l = layer(dataset, "track_points", wkbPoint, wgs84);
        for (int i = 0; i < replay.agents(); ++i) {
            const RouteLine &line = routes[static_cast<size_t>(i)];
            std::vector<int> stepAt(line.lonLat.size(), -1); // the step whose position a vertex is
            for (size_t t = 0; t < line.stepVertex.size(); ++t)
                stepAt[size_t(line.stepVertex[t])] = int(t);
            for (size_t v = 0; v < line.lonLat.size(); ++v) {
                OGRFeature feature(l->GetLayerDefn());
                feature.SetField("track_fid", i);
                feature.SetField("track_seg_id", 0);
                if (v == 0 && feature.GetFieldIndex("track_name") >= 0)
                    feature.SetField("track_name", patrolName(i).constData());
                if (stepAt[v] >= 0)
                    feature.SetField("name", QStringLiteral("Patrol %1 t=%2 node %3").arg(patrolNumber(i)).arg(stepAt[v]).arg(line.nodes[v]).toUtf8().constData());
                setDateTime(feature, "time", RouteExport::stepTime(settings, line.steps[v]), false);
                OGRPoint point(line.lonLat[v].x(), line.lonLat[v].y());
                feature.SetGeometry(&point);
                create(l, feature);
            }
        }
    }

    void writeGeoPackage(GDALDataset &dataset, OGRSpatialReference *wgs84) const
    {
        OGRLayer *lines = layer(dataset, "routes", wkbLineString, wgs84);
        field(lines, "patrol", OFTInteger);
        field(lines, "name", OFTString);
        field(lines, "start_time", OFTDateTime);
        field(lines, "end_time", OFTDateTime);
        OGRLayer *points = layer(dataset, "route_points", wkbPoint, wgs84);
        field(points, "patrol", OFTInteger);
        field(points, "step", OFTInteger);
        field(points, "minutes", OFTInteger);
        field(points, "node", OFTInteger);
        field(points, "time", OFTDateTime);
        const int frames = replay.frameCount();
        dataset.StartTransaction();
        for (int i = 0; i < replay.agents(); ++i) {
            OGRFeature feature(lines->GetLayerDefn());
            feature.SetField("patrol", patrolNumber(i));
            feature.SetField("name", patrolName(i).constData());
            // GeoPackage stores date-times in UTC (its specification, §1.1.1.1.1).
            setDateTime(feature, "start_time", RouteExport::stepTime(settings, 0), true);
            setDateTime(feature, "end_time", RouteExport::stepTime(settings, frames - 1), true);
            OGRLineString ls = line(i);
            feature.SetGeometry(&ls);
            create(lines, feature);
            const std::vector<int> route = replay.route(i);
            for (int t = 0; t < frames; ++t) {
                OGRFeature pf(points->GetLayerDefn());
                pf.SetField("patrol", patrolNumber(i));
                pf.SetField("step", t);
                pf.SetField("minutes", EpisodeReplay::minutesIntoShift(t));
                pf.SetField("node", route[static_cast<size_t>(t)]);
                setDateTime(pf, "time", RouteExport::stepTime(settings, t), true);
                const RouteLine &line = routes[static_cast<size_t>(i)];
                const QPointF &p = line.lonLat[size_t(line.stepVertex[size_t(t)])];
                OGRPoint point(p.x(), p.y());
                pf.SetGeometry(&point);
                create(points, pf);
            }
        }
        if (dataset.CommitTransaction() != OGRERR_NONE)
            fail(QStringLiteral("commit"));
    }
};

} // namespace

std::optional<RouteExport::Format> RouteExport::formatForPath(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    if (suffix == QLatin1String("geojson") || suffix == QLatin1String("json"))
        return Format::GeoJson;
    if (suffix == QLatin1String("gpx"))
        return Format::Gpx;
    if (suffix == QLatin1String("gpkg"))
        return Format::GeoPackage;
    return std::nullopt;
}

QDateTime RouteExport::stepTime(const RouteExportSettings &settings, int t)
{
    return settings.shiftStart.addSecs(60LL * EpisodeReplay::minutesIntoShift(t));
}

QDateTime RouteExport::stepTime(const RouteExportSettings &settings, double step)
{
    return settings.shiftStart.addSecs(std::llround(60.0 * EpisodeReplay::minutesIntoShift(1) * step));
}

std::vector<RouteLine> RouteExport::routeLines(const EpisodeReplay &replay, const RouteExportSettings &settings)
{
    gdal::ensureRegistered();
    auto from = gdal::epsg(settings.epsg);
    auto to = gdal::epsg(4326);
    auto ct = gdal::transformation(*from, *to, QStringLiteral("routes: EPSG:%1 to EPSG:4326").arg(settings.epsg));
    const PatrolGraph &g = replay.graph();
    const double s = settings.cellSize;
    const auto cell = [&](int node) { return CellIndex{g.row(node), g.col(node)}; };
    const auto centre = [&](int node) { return QPointF((g.col(node) + 0.5) * s, (g.row(node) + 0.5) * s); };
    std::vector<RouteLine> out(static_cast<size_t>(replay.agents()));
    for (int i = 0; i < replay.agents(); ++i) {
        const std::vector<int> route = replay.route(i);
        RouteLine &line = out[static_cast<size_t>(i)];
        std::vector<QPointF> working;
        const auto add = [&](QPointF p, double step, int node) {
            working.push_back(p);
            line.steps.push_back(step);
            line.nodes.push_back(node);
        };
        const auto way = [&](size_t t) -> const std::vector<QPointF> * { // the street way of the move into t
            if (!settings.streets || t == 0 || t >= route.size() || route[t] == route[t - 1])
                return nullptr;
            const std::vector<QPointF> &w = settings.streets->between(cell(route[t - 1]), cell(route[t]));
            return w.size() >= 2 ? &w : nullptr;
        };
        // Before its first move a patrol stands where that move's way starts, and one that never
        // moves at its cell's street point.
        QPointF start = centre(route[0]);
        if (settings.streets) {
            start = settings.streets->pointIn(cell(route[0]));
            for (size_t t = 1; t < route.size(); ++t)
                if (route[t] != route[t - 1]) {
                    if (const std::vector<QPointF> *w = way(t))
                        start = w->front();
                    break;
                }
        }
        add(start, 0.0, route[0]);
        line.stepVertex.push_back(0);
        for (size_t t = 1; t < route.size(); ++t) {
            if (route[t] == route[t - 1]) {
                add(working.back(), double(t), route[t]);
            } else if (const std::vector<QPointF> *w = way(t)) {
                // From the last position (joined straight inside its cell when the way starts
                // elsewhere in it) along the way; the inner vertices are timed by distance.
                std::vector<QPointF> path{working.back()};
                for (const QPointF &p : *w)
                    if (p != path.back())
                        path.push_back(p);
                double total = 0.0;
                for (size_t k = 1; k < path.size(); ++k)
                    total += QLineF(path[k - 1], path[k]).length();
                double done = 0.0;
                for (size_t k = 1; k + 1 < path.size(); ++k) {
                    done += QLineF(path[k - 1], path[k]).length();
                    add(path[k], double(t) - 1.0 + (total > 0.0 ? done / total : 0.5), route[t]);
                }
                add(path.back(), double(t), route[t]);
            } else {
                add(settings.streets ? settings.streets->pointIn(cell(route[t])) : centre(route[t]), double(t), route[t]);
            }
            line.stepVertex.push_back(int(working.size()) - 1);
        }
        for (QPointF p : working) {
            double x = p.x(), y = p.y();
            if (!ct->Transform(1, &x, &y))
                throw PatrolError(QStringLiteral("routes: patrol %1's route cannot be transformed from EPSG:%2 to lon/lat").arg(i + 1).arg(settings.epsg));
            line.lonLat.emplace_back(x, y);
        }
    }
    return out;
}

void RouteExport::write(const EpisodeReplay &replay, const RouteExportSettings &settings, const QString &path)
{
    const auto format = formatForPath(path);
    if (!format)
        throw PatrolError(QStringLiteral("%1: unknown route format (expected .geojson, .gpx or .gpkg)").arg(path));
    write(replay, settings, path, *format);
}

void RouteExport::write(const EpisodeReplay &replay, const RouteExportSettings &settings, const QString &path, Format format)
{
    gdal::ensureRegistered();
    if (!settings.shiftStart.isValid())
        throw PatrolError(QStringLiteral("%1: cannot write the routes: no shift start time").arg(path));
    const QFileInfo target(path);
    if (!target.absoluteDir().exists())
        throw PatrolError(QStringLiteral("%1: cannot write the routes: the folder %2 does not exist").arg(path, target.absolutePath()));
    Writer writer{replay, settings, path, {}};
    try {
        writer.routes = routeLines(replay, settings);
    } catch (const PatrolError &e) {
        throw PatrolError(QStringLiteral("%1: cannot write the routes: %2").arg(path, e.message()));
    }
    PartialFile temporary(target.absoluteFilePath(), suffixOf(format));
    GDALDriver *driver = GetGDALDriverManager()->GetDriverByName(driverName(format));
    if (!driver)
        throw PatrolError(QStringLiteral("%1: cannot write the routes: GDAL has no %2 driver").arg(path, QLatin1String(driverName(format))));
    auto wgs84 = gdal::epsg(4326);
    {
        gdal::ErrorCapture errors;
        GDALDatasetUniquePtr dataset(driver->Create(temporary.path().toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
        if (!dataset)
            throw PatrolError(QStringLiteral("%1: cannot write the routes: %2").arg(path, errors.firstFailure()));
        switch (format) {
        case Format::GeoJson:
            writer.writeGeoJson(*dataset, wgs84.get());
            break;
        case Format::Gpx:
            writer.writeGpx(*dataset, wgs84.get());
            break;
        case Format::GeoPackage:
            writer.writeGeoPackage(*dataset, wgs84.get());
            break;
        }
        dataset.reset(); // closes and flushes the file
        if (errors.hasFailure())
            throw PatrolError(QStringLiteral("%1: cannot write the routes: %2").arg(path, errors.firstFailure()));
    }
    temporary.commit(QStringLiteral("%1: cannot write the routes").arg(path));
}

} // namespace patrol
