#pragma once

#include "CrimeFilter.h"

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace patrol {

// Where the streets come from: any OGR vector source. For OSM files the `lines` layer restricted to
// `highway` features is read unless another layer is named.
struct StreetSource
{
    QString path;
    QString layer; // empty: the first layer with line features (OSM: "lines")
    QString crs;   // overrides the layer's CRS; required when the layer has none
    // Road kinds left out (RoadTypes names, in RoadTypes::all() order) wherever the layer has a
    // `highway` field, as OpenStreetMap data has; empty: every street.
    QStringList excludedRoadTypes;
};

// Crime points: any OGR point layer, or a CSV read through GDAL's CSV driver with x/y (or lon/lat)
// columns. Empty column names are recognised automatically (x/y, lon/lat, longitude/latitude, ...).
struct CrimeSource
{
    QString path;
    QString layer;
    QString xColumn;
    QString yColumn;
    QString crs;       // e.g. "EPSG:4326"; required when the layer has no CRS of its own
    QString typeField; // empty: recognised automatically when possible
    QString dateField;
};

// The zone: a polygon layer (the first polygon, or the one whose `attribute` equals `value`), or a
// WKT polygon in EPSG:4326.
struct ZoneSource
{
    QString path;
    QString layer;
    QString attribute;
    QString value;
    QString wkt;
    QString crs; // overrides the layer's CRS (not used with wkt, which is EPSG:4326)
};

// Parameters of grid-rules.md: cell size s, shift length T and snap distance D.
struct GridParameters
{
    double cellSize = 50.0;
    int steps = 50;
    double snapDistance = 100.0;

    QJsonObject toJson() const;
    static GridParameters fromJson(const QJsonObject &object);
    // The one check of the three values, wherever they come from (the CLI, a project file, the
    // studio): throws PatrolError "<label> <value>: <what is expected>", the label naming where
    // each value came from ("--cell", or "project file p.json: field \"scenario.cell_size\"").
    void validate(const QString &cellLabel = QStringLiteral("--cell"), const QString &stepsLabel = QStringLiteral("--steps"),
                  const QString &snapLabel = QStringLiteral("--snap")) const;
};

struct GridRequest
{
    StreetSource streets;
    CrimeSource crimes;
    CrimeFilter filter; // which crimes count towards sigma
    ZoneSource zone;
    GridParameters parameters;

    QJsonObject toJson() const;
    static GridRequest fromJson(const QJsonObject &object);
};

} // namespace patrol
