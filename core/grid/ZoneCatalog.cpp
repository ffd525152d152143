#include "ZoneCatalog.h"

#include "GdalSupport.h"
#include "PatrolError.h"

#include <QSet>

#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

namespace patrol {

namespace {

bool isPolygon(OGRwkbGeometryType type)
{
    const auto flat = wkbFlatten(type);
    return flat == wkbPolygon || flat == wkbMultiPolygon;
}

} // namespace

bool ZoneCatalog::isUnique(int field) const
{
    if (field < 0 || field >= fields.size() || features.empty())
        return false;
    QSet<QString> seen;
    for (const Feature &f : features) {
        const QString &v = f.values.at(field);
        if (v.trimmed().isEmpty() || seen.contains(v))
            return false;
        seen.insert(v);
    }
    return true;
}

int ZoneCatalog::suggestedNameField() const
{
    static const QStringList preferred{QStringLiteral("name"), QStringLiteral("nombre"), QStringLiteral("zone"), QStringLiteral("zona"),
                                       QStringLiteral("beat"), QStringLiteral("district"), QStringLiteral("distrito"), QStringLiteral("label"),
                                       QStringLiteral("id")};
    for (const QString &p : preferred)
        for (int i = 0; i < fields.size(); ++i)
            if (fields.at(i).compare(p, Qt::CaseInsensitive) == 0 && isUnique(i))
                return i;
    for (int i = 0; i < fields.size(); ++i)
        if (isUnique(i))
            return i;
    return -1;
}

ZoneCatalog ZoneCatalog::read(const QString &path, const QString &layerName)
{
    gdal::ensureRegistered();
    auto dataset = gdal::openVector(path, QStringLiteral("zone"));
    OGRLayer *layer = nullptr;
    if (!layerName.isEmpty()) {
        layer = dataset->GetLayerByName(layerName.toUtf8().constData());
        if (!layer)
            throw PatrolError(QStringLiteral("zone file %1: no layer \"%2\"").arg(path, layerName));
    } else {
        for (OGRLayer *l : dataset->GetLayers()) {
            if (isPolygon(l->GetGeomType())) {
                layer = l;
                break;
            }
        }
        if (!layer && dataset->GetLayerCount() > 0)
            layer = dataset->GetLayer(0);
    }
    if (!layer)
        throw PatrolError(QStringLiteral("zone file %1: it has no layer").arg(path));
    ZoneCatalog catalog;
    catalog.path = path;
    catalog.layer = QString::fromUtf8(layer->GetName());
    OGRFeatureDefn *defn = layer->GetLayerDefn();
    for (int i = 0; i < defn->GetFieldCount(); ++i)
        catalog.fields << QString::fromUtf8(defn->GetFieldDefn(i)->GetNameRef());
    // Areas in metres: through lon/lat into the UTM zone of each feature's centroid (the working
    // CRS rule of grid-rules.md); a layer without a CRS gets none.
    gdal::SpatialReferencePtr wgs84 = gdal::epsg(4326);
    gdal::SpatialReferencePtr source;
    gdal::CoordinateTransformationPtr toWgs84;
    if (const OGRSpatialReference *srs = layer->GetSpatialRef()) {
        source = gdal::traditionalOrderCopy(*srs);
        gdal::ErrorCapture quiet;
        toWgs84.reset(OGRCreateCoordinateTransformation(source.get(), wgs84.get()));
    }
    gdal::ErrorCapture errors;
    layer->ResetReading();
    for (auto &feature : *layer) {
        const OGRGeometry *g = feature->GetGeometryRef();
        if (!g || !isPolygon(g->getGeometryType())) {
            ++catalog.otherFeatures;
            continue;
        }
        Feature f;
        for (int i = 0; i < defn->GetFieldCount(); ++i)
            f.values << (feature->IsFieldSetAndNotNull(i) ? QString::fromUtf8(feature->GetFieldAsString(i)) : QString());
        if (wkbFlatten(g->getGeometryType()) == wkbMultiPolygon)
            f.parts = g->toMultiPolygon()->getNumGeometries();
        if (toWgs84) {
            std::unique_ptr<OGRGeometry> copy(g->clone());
            gdal::ErrorCapture quiet;
            OGRPoint centre;
            if (copy->transform(toWgs84.get()) == OGRERR_NONE && copy->Centroid(&centre) == OGRERR_NONE) {
                gdal::SpatialReferencePtr utm = gdal::epsg(gdal::utmEpsg(centre.getX(), centre.getY()));
                gdal::CoordinateTransformationPtr toUtm(OGRCreateCoordinateTransformation(wgs84.get(), utm.get()));
                if (toUtm && copy->transform(toUtm.get()) == OGRERR_NONE) {
                    const auto flat = wkbFlatten(copy->getGeometryType());
                    f.areaKm2 = (flat == wkbPolygon ? copy->toPolygon()->get_Area() : copy->toMultiPolygon()->get_Area()) / 1.0e6;
                }
            }
        }
        catalog.features.push_back(std::move(f));
    }
    if (errors.hasFailure() && catalog.features.empty())
        throw PatrolError(QStringLiteral("zone file %1: reading failed: %2").arg(path, errors.firstFailure()));
    if (catalog.features.empty())
        throw PatrolError(QStringLiteral("zone file %1, layer \"%2\": it has no polygon features (expected Polygon or MultiPolygon zones)").arg(path, catalog.layer));
    return catalog;
}

} // namespace patrol
