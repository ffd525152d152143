#pragma once

#include <QPointF>
#include <QString>
#include <QStringList>

#include <vector>

namespace patrol {

// Geometry already reprojected into the working CRS (metres, x = easting, y = northing).

// One street feature: all parts of a MultiLineString form one feature (grid-rules.md rule e).
struct StreetFeature
{
    std::vector<std::vector<QPointF>> parts;
    QString name; // from a name-like attribute when the layer has one, else empty
};

// One crime point (each part of a MultiPoint is its own crime), with the fields kept for filtering.
struct CrimeRecord
{
    QPointF position;  // as read, in the working CRS
    QString type;      // empty when no type field was named or recognised
    QString dateTime;  // ISO 8601 text when a date field was named or recognised, else empty
};

// What happened to a crime when the grid was built (grid-rules.md rule h).
enum class CrimeFate
{
    Kept,            // counted in a kept cell
    TooFarFromStreet,// farther than the snap distance D from every street
    OutsideKeptCells,// snapped (or raw) point falls in a cell that is not kept
    FilteredOut      // left out by the crime filter (type or date), never snapped
};

struct SnappedCrime
{
    QPointF snapped;           // point counted (the raw point when D = 0)
    double snapDistance = 0.0; // metres
    CrimeFate fate = CrimeFate::Kept;
    int node = -1;             // kept node that counts it, or -1
};

// A polygon zone: the first ring is the outer boundary, the others are holes.
struct ZonePolygon
{
    QString name;
    std::vector<std::vector<QPointF>> rings;
};

} // namespace patrol
