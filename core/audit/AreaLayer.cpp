#include "AreaLayer.h"

#include "CellTable.h"
#include "PatrolError.h"
#include "grid/GdalSupport.h"

#include <ogr_geometry.h>
#include <ogrsf_frmts.h>

#include <algorithm>
#include <cmath>
#include <memory>

namespace patrol {

QJsonObject AreaShare::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("name"), name);
    o.insert(QStringLiteral("cells"), cells);
    o.insert(QStringLiteral("weight"), weight);
    o.insert(QStringLiteral("patrol_share"), patrolShare);
    o.insert(QStringLiteral("crime_share"), crimeShare);
    o.insert(QStringLiteral("weight_share"), weightShare);
    o.insert(QStringLiteral("exposure_ratio"), exposureRatio ? QJsonValue(*exposureRatio) : QJsonValue(QJsonValue::Null));
    o.insert(QStringLiteral("highest"), highest);
    o.insert(QStringLiteral("lowest"), lowest);
    return o;
}

AreaLayer::AreaLayer(std::vector<Area> areas, std::vector<int> nodeArea)
    : m_areas(std::move(areas)), m_nodeArea(std::move(nodeArea))
{
}

namespace {

bool isAreaPolygon(OGRwkbGeometryType type)
{
    const auto flat = wkbFlatten(type);
    return flat == wkbPolygon || flat == wkbMultiPolygon;
}

int areaFieldIndex(OGRFeatureDefn &defn, const QString &name, const QString &path, const QString &flag)
{
    QStringList fields;
    for (int i = 0; i < defn.GetFieldCount(); ++i) {
        const QString f = QString::fromUtf8(defn.GetFieldDefn(i)->GetNameRef());
        if (f.compare(name, Qt::CaseInsensitive) == 0)
            return i;
        fields << f;
    }
    throw PatrolError(QStringLiteral("areas file %1: there is no field \"%2\" (%3); the fields are: %4").arg(path, name, flag, fields.join(QStringLiteral(", "))));
}

} // namespace

AreaLayer AreaLayer::read(const QString &path, const QString &nameField, const QString &weightField, const CellTable &cells, int epsg, double cellSize,
                          const QString &layerName)
{
    if (!(cellSize > 0.0) || !std::isfinite(cellSize))
        throw PatrolError(QStringLiteral("--cell: expected a cell size in metres > 0, got %1").arg(cellSize));
    gdal::ensureRegistered();
    auto dataset = gdal::openVector(path, QStringLiteral("areas"));
    OGRLayer *layer = nullptr;
    if (!layerName.isEmpty()) {
        layer = dataset->GetLayerByName(layerName.toUtf8().constData());
        if (!layer)
            throw PatrolError(QStringLiteral("areas file %1: no layer \"%2\"").arg(path, layerName));
    } else {
        for (OGRLayer *l : dataset->GetLayers()) {
            if (isAreaPolygon(l->GetGeomType())) {
                layer = l;
                break;
            }
        }
        if (!layer && dataset->GetLayerCount() > 0)
            layer = dataset->GetLayer(0);
    }
    if (!layer)
        throw PatrolError(QStringLiteral("areas file %1: it has no layer").arg(path));
    const QString layerLabel = QString::fromUtf8(layer->GetName());
    const OGRSpatialReference *layerSrs = layer->GetSpatialRef();
    // A GeoPackage without a CRS reports the placeholders "Undefined geographic SRS" / "Undefined
    // Cartesian SRS" (srs_id 0 and −1 of the GeoPackage standard): no place on the globe either.
    const bool undefined = layerSrs && !layerSrs->GetAuthorityCode(nullptr)
                           && QString::fromUtf8(layerSrs->GetName() ? layerSrs->GetName() : "").startsWith(QLatin1String("Undefined "), Qt::CaseInsensitive);
    if (!layerSrs || layerSrs->IsEmpty() || layerSrs->IsLocal() || undefined)
        throw PatrolError(QStringLiteral("areas file %1, layer \"%2\": the layer has no CRS (expected polygons with a coordinate reference system)").arg(path, layerLabel));
    OGRFeatureDefn &defn = *layer->GetLayerDefn();
    const int nameIndex = areaFieldIndex(defn, nameField, path, QStringLiteral("--area-field"));
    const int weightIndex = areaFieldIndex(defn, weightField, path, QStringLiteral("--weight-field"));
    const OGRFieldType weightType = defn.GetFieldDefn(weightIndex)->GetType();
    if (weightType != OFTInteger && weightType != OFTInteger64 && weightType != OFTReal)
        throw PatrolError(QStringLiteral("areas file %1: field \"%2\" (--weight-field) is %3, expected a number (Integer or Real)")
                              .arg(path, weightField, QString::fromUtf8(OGRFieldDefn::GetFieldTypeName(weightType))));

    const gdal::SpatialReferencePtr source = gdal::traditionalOrderCopy(*layerSrs);
    AreaLayer result;
    result.m_path = path;
    if (epsg == 0) {
        OGREnvelope extent;
        if (layer->GetExtent(&extent, TRUE) != OGRERR_NONE)
            throw PatrolError(QStringLiteral("areas file %1, layer \"%2\": the layer has no extent (is it empty?)").arg(path, layerLabel));
        auto wgs84 = gdal::epsg(4326);
        auto toWgs84 = gdal::transformation(*source, *wgs84, QStringLiteral("areas file %1").arg(path));
        double x = (extent.MinX + extent.MaxX) / 2.0, y = (extent.MinY + extent.MaxY) / 2.0;
        if (!toWgs84->Transform(1, &x, &y))
            throw PatrolError(QStringLiteral("areas file %1: the centre of the layer cannot be placed on the globe").arg(path));
        epsg = gdal::utmEpsg(x, y);
    }
    result.m_epsg = epsg;
    const auto working = gdal::epsg(epsg);
    auto toWorking = gdal::transformation(*source, *working, QStringLiteral("areas file %1").arg(path));

    std::vector<std::unique_ptr<OGRGeometry>> polygons;
    std::vector<OGREnvelope> envelopes;
    layer->ResetReading();
    gdal::ErrorCapture errors;
    for (auto &feature : *layer) {
        const OGRGeometry *g = feature->GetGeometryRef();
        if (!g || !isAreaPolygon(g->getGeometryType()))
            continue;
        Area area;
        area.name = feature->IsFieldSetAndNotNull(nameIndex) ? QString::fromUtf8(feature->GetFieldAsString(nameIndex)) : QString();
        if (!feature->IsFieldSetAndNotNull(weightIndex))
            throw PatrolError(QStringLiteral("areas file %1: area \"%2\" has no value in field \"%3\" (--weight-field)").arg(path, area.name, weightField));
        area.weight = feature->GetFieldAsDouble(weightIndex);
        if (!(area.weight >= 0.0) || !std::isfinite(area.weight))
            throw PatrolError(QStringLiteral("areas file %1: area \"%2\" has %3 = %4, expected a number >= 0 (--weight-field)")
                                  .arg(path, area.name, weightField)
                                  .arg(area.weight));
        std::unique_ptr<OGRGeometry> copy(g->clone());
        if (copy->transform(toWorking.get()) != OGRERR_NONE)
            throw PatrolError(QStringLiteral("areas file %1: area \"%2\" cannot be reprojected into EPSG:%3").arg(path, area.name).arg(epsg));
        OGREnvelope e;
        copy->getEnvelope(&e);
        envelopes.push_back(e);
        polygons.push_back(std::move(copy));
        result.m_areas.push_back(area);
    }
    if (result.m_areas.empty())
        throw PatrolError(QStringLiteral("areas file %1, layer \"%2\": it has no polygon features (expected Polygon or MultiPolygon areas)").arg(path, layerLabel));

    result.m_nodeArea.assign(static_cast<size_t>(cells.size()), -1);
    int placed = 0;
    for (const GridCell &cell : cells.cells()) {
        if (!cell.zone)
            continue;
        OGRPoint centre((cell.col + 0.5) * cellSize, (cell.row + 0.5) * cellSize);
        for (size_t k = 0; k < polygons.size(); ++k) {
            const OGREnvelope &e = envelopes[k];
            if (centre.getX() < e.MinX || centre.getX() > e.MaxX || centre.getY() < e.MinY || centre.getY() > e.MaxY)
                continue;
            if (polygons[k]->Contains(&centre)) {
                result.m_nodeArea[static_cast<size_t>(cell.node)] = static_cast<int>(k);
                ++placed;
                break;
            }
        }
    }
    if (placed == 0)
        throw PatrolError(QStringLiteral("areas file %1: no zone cell lies in any area (cell centres placed in EPSG:%2 with %3 m cells; "
                                         "if the grid was built in another CRS or cell size, name them with --crs EPSG:N and --cell S)")
                              .arg(path)
                              .arg(epsg)
                              .arg(cellSize));
    return result;
}

std::vector<AreaShare> AreaLayer::shares(const std::vector<double> &patrolShare, const std::vector<double> &crimeShare, const std::vector<int> &zoneNodes) const
{
    std::vector<AreaShare> all(m_areas.size());
    for (size_t k = 0; k < m_areas.size(); ++k) {
        all[k].name = m_areas[k].name;
        all[k].weight = m_areas[k].weight;
    }
    for (int v : zoneNodes) {
        const int k = v < static_cast<int>(m_nodeArea.size()) ? m_nodeArea[static_cast<size_t>(v)] : -1;
        if (k < 0)
            continue;
        AreaShare &a = all[static_cast<size_t>(k)];
        ++a.cells;
        a.patrolShare += patrolShare[static_cast<size_t>(v)];
        a.crimeShare += crimeShare[static_cast<size_t>(v)];
    }
    std::vector<AreaShare> listed;
    double weightTotal = 0.0;
    for (const AreaShare &a : all) {
        if (a.cells > 0) {
            listed.push_back(a);
            weightTotal += a.weight;
        }
    }
    int highest = -1, lowest = -1;
    for (size_t k = 0; k < listed.size(); ++k) {
        AreaShare &a = listed[k];
        a.weightShare = weightTotal > 0.0 ? a.weight / weightTotal : 0.0;
        if (a.weightShare > 0.0)
            a.exposureRatio = a.patrolShare / a.weightShare;
        if (!a.exposureRatio)
            continue;
        if (highest < 0 || *a.exposureRatio > *listed[static_cast<size_t>(highest)].exposureRatio)
            highest = static_cast<int>(k);
        if (lowest < 0 || *a.exposureRatio < *listed[static_cast<size_t>(lowest)].exposureRatio)
            lowest = static_cast<int>(k);
    }
    if (highest >= 0)
        listed[static_cast<size_t>(highest)].highest = true;
    if (lowest >= 0)
        listed[static_cast<size_t>(lowest)].lowest = true;
    return listed;
}

} // namespace patrol
