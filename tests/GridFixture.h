#pragma once

// Helpers for the grid tests: small vector fixtures written with GDAL in a metric CRS.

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

} // namespace patrol::test
