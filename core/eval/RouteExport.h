#pragma once

#include <QDateTime>
#include <QPointF>
#include <QString>

#include <optional>
#include <vector>

namespace patrol {

class EpisodeReplay;
class StreetPath;

// Where the replayed routes are on the ground and in time.
struct RouteExportSettings
{
    int epsg = 0;           // working CRS of the grid (a WGS 84 / UTM zone)
    double cellSize = 50.0; // s, metres: cell (row, col) centre = ((col + 0.5)·s, (row + 0.5)·s)
    // Time of t = 0 in the zone's own time zone (a QDateTime with that QTimeZone, or local time);
    // step t is shiftStart + 10 min·t.
    QDateTime shiftStart;
    // Lines along the streets: each move runs along the street that joins its two cells
    // (StreetPath::between), with extra vertices at the street's turns; null: straight from cell
    // centre to cell centre. Not owned.
    const StreetPath *streets = nullptr;
};

// One patrol's route as written, in lon/lat: every vertex with the step it belongs to (a step's
// own position carries t; a vertex on the way from t − 1 to t carries the fraction of the way done,
// t − 1 + f, which times it) and its cell's node, and for each step t = 0..T the vertex that is
// the patrol's position then (a patrol that stays repeats its vertex, so there is one per step).
struct RouteLine
{
    std::vector<QPointF> lonLat;
    std::vector<double> steps;
    std::vector<int> nodes;
    std::vector<int> stepVertex; // [T + 1]
};

// Writes the routes of an EpisodeReplay for GIS tools, in EPSG:4326 (lon/lat), one feature per
// patrol with its T + 1 positions t = 0..T (the start node first, whatever the route kind), each
// the centre of its cell, or with settings.streets the street point of its cell, joined along the
// streets. Every file goes through a temporary file in the same folder and a rename;
// errors throw PatrolError naming the file.
//
// What each format holds (what GIS users expect of it):
// Patrols are numbered from 1 (field patrol, name "Patrol 1"), as everywhere people read them.
// * GeoJSON (RFC 7946): a FeatureCollection of LineStrings, properties patrol, name, start_time,
//   end_time, and the per-vertex arrays coordTimes (ISO 8601 with the shift's UTC offset,
//   "2026-12-17T08:00:00+01:00"; the array is the convention of converters such as togeojson),
//   steps (t; a vertex on the way to t carries t) and nodes.
// * GPX 1.1: one <trk> per patrol with one <trkseg> whose <trkpt>s (every vertex) carry <time>,
//   with the offset; the steps' own points are named "Patrol i t=… node …".
// * GeoPackage: layer "routes" (LineString per patrol: patrol, name, start_time, end_time) and layer
//   "route_points" (one Point per patrol and step: patrol, step, minutes, node, time as a DateTime
//   field, for QGIS's temporal controller); in UTC, as the GeoPackage specification requires.
class RouteExport
{
public:
    enum class Format { GeoJson, Gpx, GeoPackage };

    // By suffix: .geojson/.json, .gpx, .gpkg.
    static std::optional<Format> formatForPath(const QString &path);
    // Every patrol's route line, [N].
    static std::vector<RouteLine> routeLines(const EpisodeReplay &replay, const RouteExportSettings &settings);
    static QDateTime stepTime(const RouteExportSettings &settings, int t);
    // The time of a fractional step (to the second).
    static QDateTime stepTime(const RouteExportSettings &settings, double step);

    static void write(const EpisodeReplay &replay, const RouteExportSettings &settings, const QString &path);
    static void write(const EpisodeReplay &replay, const RouteExportSettings &settings, const QString &path, Format format);
};

} // namespace patrol
