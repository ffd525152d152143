#pragma once

#include <QString>
#include <QStringList>

#include <vector>

namespace patrol {

// What a vector layer holds, as the studio's layer chooser shows it.
struct VectorLayerInfo
{
    // None: no geometry at all (a plain table); Other: any other type, mixed ("Unknown") included.
    enum class Kind { None, Point, Line, Polygon, Other };
    QString name;
    QString geometryType; // OGR's name, e.g. "Line String", "Point", "None"
    Kind kind = Kind::None;
    long long featureCount = -1; // -1 when the driver cannot tell cheaply
    QString crs;                 // "EPSG:n" when known, else the CRS name; empty when none
    QStringList fields;          // attribute field names, in layer order

    // Lists the layers of any GDAL vector file; throws PatrolError naming the file when GDAL
    // cannot open it.
    static std::vector<VectorLayerInfo> list(const QString &path);
    // Whether one of the first `limit` features of `layer` has a geometry of `kind`: for a layer
    // whose declared type does not tell (Other, such as a GeoJSON of mixed geometries). Throws
    // PatrolError naming the file when it or the layer cannot be read.
    static bool holdsKind(const QString &path, const QString &layer, Kind kind, int limit = 10000);
    // The first layer of that kind, or -1.
    static int firstOfKind(const std::vector<VectorLayerInfo> &layers, Kind kind);
};

} // namespace patrol
