#pragma once

#include <QJsonObject>
#include <QString>

namespace patrol {

// A background layer of the map, under the heat map: any raster GDAL opens (GeoTIFF, MBTiles, a
// GeoPackage's tiles, an XYZ or WMS service described by a GDAL WMS XML file or "WMS:" string), or
// any vector layer (drawn as points, lines and polygons). It only shows context; it never enters
// the grid.
struct BackgroundSource
{
    QString path;                            // a file, or a GDAL connection string
    QString layer;                           // a vector layer or raster subdataset; empty: the first
    bool visible = true;
    double opacity = 0.6;                    // 0..1
    QString colour = QStringLiteral("#e66101"); // vector layers: "#rrggbb" (orange: apart from viridis)

    // The name the Layers dock shows: the file's base name, and the layer when one is named.
    QString displayName() const;
    // A path GDAL opens by itself, not a file (an XML description or a "DRIVER:" connection string).
    bool isConnectionString() const { return isConnectionString(path); }
    static bool isConnectionString(const QString &path);

    // A GDAL WMS description of an XYZ tile service ("https://tile.example.org/{z}/{x}/{y}.png",
    // web-mercator tiles of 256 px), which GDAL's WMS driver reads like a raster file; any other
    // text (a "WMS:" URL, a GDAL XML file's contents) is returned as it is.
    static QString tileServicePath(const QString &url, int maxZoom = 19);

    QJsonObject toJson() const;
    // Throws PatrolError "<context>: field "<key>" must be ..." for a missing path, an opacity
    // outside 0..1 or a colour that is not #rrggbb.
    static BackgroundSource fromJson(const QJsonObject &object, const QString &context);
    friend bool operator==(const BackgroundSource &, const BackgroundSource &) = default;
};

} // namespace patrol
