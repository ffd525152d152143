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
    // Time of t = 0 in the zone's own time zone (a QDateTime with that QTimeZone, or local time);
    // step t is shiftStart + 10 min·t.
    QDateTime shiftStart;
};

// Writes the routes of an EpisodeReplay for GIS tools, in EPSG:4326 (lon/lat), one feature per
// patrol with its T + 1 positions t = 0..T (the start node first, whatever the route kind), each
// the centre of its cell. Every file goes through a temporary file in the same folder and a rename;
// errors throw PatrolError naming the file.
//
// What each format holds (what GIS users expect of it):
// Patrols are numbered from 1 (field patrol, name "Patrol 1"), as everywhere people read them.
// * GeoJSON (RFC 7946): a FeatureCollection of LineStrings, properties patrol, name, start_time,
//   end_time, and the per-vertex arrays coordTimes (ISO 8601 with the shift's UTC offset,
//   "2026-12-17T08:00:00+01:00"; the array is the convention of converters such as togeojson),
//   steps (t) and nodes.
// * GPX 1.1: one <trk> per patrol with one <trkseg> whose <trkpt>s carry <time>, with the offset.
// * GeoPackage: layer "routes" (LineString per patrol: patrol, name, start_time, end_time) and layer
//   "route_points" (one Point per patrol and step: patrol, step, minutes, node, time as a DateTime
//   field, for QGIS's temporal controller); in UTC, as the GeoPackage specification requires.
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
