#pragma once

#include <QDateTime>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

namespace patrol {

class EpisodeReplay;

// Where the replayed routes are on the ground and in time.
struct RouteExportSettings
{
    int epsg = 0;           // working CRS of the grid (a WGS 84 / UTM zone)
    double cellSize = 50.0; // s, metres: cell (row, col) centre = ((col + 0.5)·s, (row + 0.5)·s)
    QDateTime shiftStart;   // time of t = 0; step t is shiftStart + 10 min·t (UTC written)
};

// Writes the routes of an EpisodeReplay for GIS tools, in EPSG:4326 (lon/lat), one feature per
// patrol with its T + 1 positions t = 0..T (the start node first, whatever the route kind), each
// the centre of its cell. Every file goes through a temporary file in the same folder and a rename;
// errors throw PatrolError naming the file.
//
// What each format holds (what GIS users expect of it):
// * GeoJSON (RFC 7946): a FeatureCollection of LineStrings, properties patrol, name ("patrol_0"),
//   start_time, end_time, and the per-vertex arrays coordTimes (ISO 8601 UTC, the convention of
//   GPX-to-GeoJSON converters such as togeojson), steps (t) and nodes.
// * GPX 1.1: one <trk> per patrol (name patrol_i) with one <trkseg> whose <trkpt>s carry <time>.
// * GeoPackage: layer "routes" (LineString per patrol: patrol, name, start_time, end_time) and layer
//   "route_points" (one Point per patrol and step: patrol, step, minutes, node, time as a DateTime
//   field, for QGIS's temporal controller).
class RouteExport
{
public:
    enum class Format { GeoJson, Gpx, GeoPackage };

    // By suffix: .geojson/.json, .gpx, .gpkg.
    static std::optional<Format> formatForPath(const QString &path);
    // Lon/lat of every patrol's positions t = 0..T, [N][T+1].
    static std::vector<std::vector<QPointF>> lonLatRoutes(const EpisodeReplay &replay, const RouteExportSettings &settings);
    static QDateTime stepTime(const RouteExportSettings &settings, int t);

    static void write(const EpisodeReplay &replay, const RouteExportSettings &settings, const QString &path);
    static void write(const EpisodeReplay &replay, const RouteExportSettings &settings, const QString &path, Format format);
};

} // namespace patrol
