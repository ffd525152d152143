#include "VectorLayerInfo.h"

#include "GdalSupport.h"
#include "PatrolError.h"

namespace patrol {

namespace {

VectorLayerInfo::Kind kindOf(OGRwkbGeometryType type)
{
    switch (wkbFlatten(type)) {
    case wkbNone:
        return VectorLayerInfo::Kind::None;
    case wkbPoint:
    case wkbMultiPoint:
        return VectorLayerInfo::Kind::Point;
    case wkbLineString:
    case wkbMultiLineString:
        return VectorLayerInfo::Kind::Line;
    case wkbPolygon:
    case wkbMultiPolygon:
        return VectorLayerInfo::Kind::Polygon;
    default:
        return VectorLayerInfo::Kind::Other;
    }
}

} // namespace

std::vector<VectorLayerInfo> VectorLayerInfo::list(const QString &path)
{
    auto dataset = gdal::openVector(path, QStringLiteral("vector"));
    std::vector<VectorLayerInfo> out;
    for (OGRLayer *layer : dataset->GetLayers()) {
        VectorLayerInfo info;
        info.name = QString::fromUtf8(layer->GetName());
        const OGRwkbGeometryType type = layer->GetGeomType();
        info.geometryType = QString::fromUtf8(OGRGeometryTypeToName(type));
        info.kind = kindOf(type);
        info.featureCount = layer->GetFeatureCount(FALSE);
        const OGRFeatureDefn *definition = layer->GetLayerDefn();
        for (int f = 0; f < definition->GetFieldCount(); ++f)
            info.fields << QString::fromUtf8(definition->GetFieldDefn(f)->GetNameRef());
        if (const OGRSpatialReference *srs = layer->GetSpatialRef()) {
            const char *authority = srs->GetAuthorityName(nullptr);
            const char *code = srs->GetAuthorityCode(nullptr);
            if (authority && code)
                info.crs = QStringLiteral("%1:%2").arg(QString::fromUtf8(authority), QString::fromUtf8(code));
            else if (srs->GetName())
                info.crs = QString::fromUtf8(srs->GetName());
        }
        out.push_back(std::move(info));
    }
    return out;
}

bool VectorLayerInfo::holdsKind(const QString &path, const QString &layerName, Kind kind, int limit)
{
    auto dataset = gdal::openVector(path, QStringLiteral("vector"));
    OGRLayer *layer = dataset->GetLayerByName(layerName.toUtf8().constData());
    if (!layer)
        throw PatrolError(QStringLiteral("vector file %1: it has no layer \"%2\"").arg(path, layerName));
    layer->ResetReading();
    for (int i = 0; i < limit; ++i) {
        const OGRFeatureUniquePtr feature(layer->GetNextFeature());
        if (!feature)
            break;
        const OGRGeometry *g = feature->GetGeometryRef();
        if (g && !g->IsEmpty() && kindOf(g->getGeometryType()) == kind)
            return true;
    }
    return false;
}

int VectorLayerInfo::firstOfKind(const std::vector<VectorLayerInfo> &layers, Kind kind)
{
    for (size_t i = 0; i < layers.size(); ++i)
        if (layers[i].kind == kind)
            return static_cast<int>(i);
    return -1;
}

} // namespace patrol
