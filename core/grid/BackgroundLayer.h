#pragma once

#include "BackgroundSource.h"

#include <QPointF>
#include <QRectF>
#include <QString>
#include <QtGlobal>

#include <vector>

namespace patrol {

// A background layer read into the working CRS, ready to draw. A raster is warped once, over the
// project's area only and at most maxSide pixels on a side, so a city-wide GeoTIFF or a world-wide
// tile service costs a few megabytes; a vector layer keeps the features inside that area.
struct BackgroundLayer
{
    enum class Kind { Raster, Vector };
    Kind kind = Kind::Vector;
    QString description; // what was read, for the Layers dock's tooltip ("raster 512 × 512 px, …")

    // Raster: width × height pixels, row 0 at the north, as 0xAARRGGBB (not premultiplied);
    // pixels outside the source are transparent. `world` is the area they cover in the working
    // CRS (x = easting from left(), y = northing from top() up to bottom(): QRectF's y grows north).
    int width = 0;
    int height = 0;
    std::vector<quint32> argb;
    QRectF world;

    // Vector: each part of a multi-geometry on its own; polygons as rings (the first the outer one).
    std::vector<QPointF> points;
    std::vector<std::vector<QPointF>> lines;
    std::vector<std::vector<std::vector<QPointF>>> polygons;

    bool isEmpty() const { return argb.empty() && points.empty() && lines.empty() && polygons.empty(); }

    // Most vertices a vector layer may keep (about 32 MB); more is refused with a hint to clip it.
    static constexpr long long maxVertices = 2'000'000;

    // Reads `source` into EPSG `epsg`, keeping what falls inside `area` (working CRS; a null area
    // keeps everything). `source.layer` names a vector layer or a raster subdataset (a tile
    // table); a file with a single raster reads that one. Throws PatrolError "background layer <path>: ..." when the file is missing
    // or unreadable, has no such layer, is not georeferenced, or holds too many vertices.
    static BackgroundLayer read(const BackgroundSource &source, int epsg, const QRectF &area, int maxSide = 2048);
};

} // namespace patrol
