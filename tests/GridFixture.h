#pragma once

// Helpers for the grid tests: small vector fixtures written with GDAL in a metric CRS.

#include "grid/GridRequest.h"

#include <QFile>
#include <QString>
#include <QStringList>

#include <gdal_priv.h>
#include <ogr_spatialref.h>
#include <ogrsf_frmts.h>

namespace patrol::test {

// Local fixture coordinates (u, v) in metres map to EPSG:32631 (UTM 31 N, central meridian 3° E)
// as x = 500000 + u, y = 5000000 + v; with s = 50 the global cell is
// col = 10000 + floor(u / 50), row = 100000 + floor(v / 50).
constexpr double kX0 = 500000.0;
constexpr double kY0 = 5000000.0;
constexpr int kCol0 = 10000;
constexpr int kRow0 = 100000;

inline QString xy(double u, double v)
{
    return QStringLiteral("%1 %2").arg(kX0 + u, 0, 'f', 6).arg(kY0 + v, 0, 'f', 6);
}

// Writes (or adds) a layer of WKT geometries to a GeoPackage; an empty epsg writes no CRS.
inline bool writeLayer(const QString &path, const char *layerName, OGRwkbGeometryType type, const QStringList &wkts,
                       int epsg = 32631, const char *driverName = "GPKG")
{
    GDALAllRegister();
    GDALDatasetUniquePtr dataset(GDALDataset::Open(path.toUtf8().constData(), GDAL_OF_VECTOR | GDAL_OF_UPDATE));
    if (!dataset) {
        GDALDriver *driver = GetGDALDriverManager()->GetDriverByName(driverName);
        dataset.reset(driver->Create(path.toUtf8().constData(), 0, 0, 0, GDT_Unknown, nullptr));
    }
    if (!dataset)
        return false;
    OGRSpatialReference srs;
    srs.SetAxisMappingStrategy(OAMS_TRADITIONAL_GIS_ORDER);
    if (epsg)
        srs.importFromEPSG(epsg);
    OGRLayer *layer = dataset->CreateLayer(layerName, epsg ? &srs : nullptr, type, nullptr);
    if (!layer)
        return false;
    OGRFieldDefn id("id", OFTInteger);
    layer->CreateField(&id);
    int n = 0;
    for (const QString &wkt : wkts) {
        OGRFeature feature(layer->GetLayerDefn());
        feature.SetField("id", n++);
        OGRGeometry *geometry = nullptr;
        const QByteArray text = wkt.toUtf8();
        if (OGRGeometryFactory::createFromWkt(text.constData(), nullptr, &geometry) != OGRERR_NONE)
            return false;
        feature.SetGeometryDirectly(geometry);
        if (layer->CreateFeature(&feature) != OGRERR_NONE)
            return false;
    }
    return true;
}

// The crime-filter fixture, in folder `dir`: one street along v = 100 from u = 10 to 190, so the
// cells of rows 1 and 2, columns 0..3 are walkable and, with the zone covering them all, kept;
// nodes 0..3 are row 2, columns 0..3 (node order: north row first, then west to east). The crimes
// are a CSV (EPSG:32631, columns x, y, category, reported); each snaps straight up or down onto
// the street (v = 100), which lies on the row 1 / row 2 boundary and so falls in row 2:
//   1 (60, 120)  theft     2021-01-05           -> column 1 -> node 1
//   2 (130, 80)  burglary  2021-02-10           -> column 2 -> node 2
//   3 (140, 90)  theft     2021-03-01T22:15:00  -> column 2 -> node 2
//   4 (20, 110)  theft     (no date)            -> column 0 -> node 0
//   5 (170, 105) assault   2021-02-28           -> column 3 -> node 3
// Returns the request that builds it (no filter); an empty streets path if writing failed.
inline GridRequest writeCrimeFilterFixture(const QString &dir)
{
    GridRequest request;
    const QString gpkg = dir + QStringLiteral("/city.gpkg");
    if (!writeLayer(gpkg, "streets", wkbLineString, {QStringLiteral("LINESTRING(%1, %2)").arg(xy(10, 100), xy(190, 100))})
        || !writeLayer(gpkg, "zone", wkbPolygon,
                       {QStringLiteral("POLYGON((%1, %2, %3, %4, %1))").arg(xy(0, 0), xy(200, 0), xy(200, 200), xy(0, 200))}))
        return request;
    const QString csv = dir + QStringLiteral("/crimes.csv");
    QFile file(csv);
    if (!file.open(QIODevice::WriteOnly))
        return request;
    file.write("x,y,category,reported\n");
    const auto row = [&](double u, double v, const char *type, const char *date) {
        file.write(QStringLiteral("%1,%2,%3,%4\n").arg(kX0 + u, 0, 'f', 3).arg(kY0 + v, 0, 'f', 3).arg(QLatin1String(type), QLatin1String(date)).toUtf8());
    };
    row(60, 120, "theft", "2021-01-05");
    row(130, 80, "burglary", "2021-02-10");
    row(140, 90, "theft", "2021-03-01T22:15:00");
    row(20, 110, "theft", "");
    row(170, 105, "assault", "2021-02-28");
    file.close();
    request.streets.path = gpkg;
    request.streets.layer = QStringLiteral("streets");
    request.zone.path = gpkg;
    request.zone.layer = QStringLiteral("zone");
    request.crimes.path = csv;
    request.crimes.crs = QStringLiteral("EPSG:32631");
    request.crimes.typeField = QStringLiteral("category");
    request.crimes.dateField = QStringLiteral("reported");
    return request;
}

} // namespace patrol::test
