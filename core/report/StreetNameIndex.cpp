#include "StreetNameIndex.h"

#include "PatrolError.h"
#include "grid/GdalSupport.h"
#include "grid/RoadTypes.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace patrol {

namespace {

bool isLineType(OGRwkbGeometryType type)
{
    const OGRwkbGeometryType flat = wkbFlatten(type);
    return flat == wkbLineString || flat == wkbMultiLineString;
}

int fieldIndex(OGRFeatureDefn &defn, const QString &name)
{
    for (int i = 0; i < defn.GetFieldCount(); ++i)
        if (QString::fromUtf8(defn.GetFieldDefn(i)->GetNameRef()).compare(name, Qt::CaseInsensitive) == 0)
            return i;
    return -1;
}

OGRLayer &streetsLayer(GDALDataset &dataset, const StreetSource &source, bool osm)
{
    OGRLayer *layer = nullptr;
    const QString wanted = !source.layer.isEmpty() ? source.layer : osm ? QStringLiteral("lines") : QString();
    if (!wanted.isEmpty()) {
        layer = dataset.GetLayerByName(wanted.toUtf8().constData());
        if (!layer)
            throw PatrolError(QStringLiteral("streets file %1: there is no layer \"%2\"").arg(source.path, wanted));
        return *layer;
    }
    for (OGRLayer *l : dataset.GetLayers()) {
        if (isLineType(l->GetGeomType()))
            return *l;
    }
    if (dataset.GetLayerCount() == 0)
        throw PatrolError(QStringLiteral("streets file %1: it has no layer").arg(source.path));
    return *dataset.GetLayer(0);
}

void appendLine(const OGRLineString &line, OGRCoordinateTransformation &ct, std::vector<std::vector<QPointF>> &parts, const QString &path)
{
    const int n = line.getNumPoints();
    if (n < 2)
        return;
    std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        x[static_cast<size_t>(i)] = line.getX(i);
        y[static_cast<size_t>(i)] = line.getY(i);
    }
    std::vector<int> ok(static_cast<size_t>(n), 0);
    gdal::ErrorCapture quiet;
    ct.Transform(n, x.data(), y.data(), nullptr, ok.data());
    std::vector<QPointF> part;
    part.reserve(static_cast<size_t>(n));
    for (size_t i = 0; i < x.size(); ++i) {
        if (!ok[i] || !std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw PatrolError(QStringLiteral("streets file %1: a coordinate cannot be transformed to the working CRS").arg(path));
        part.emplace_back(x[i], y[i]);
    }
    parts.push_back(std::move(part));
}

} // namespace

StreetNameIndex StreetNameIndex::read(const StreetSource &source, int epsg)
{
    auto dataset = gdal::openVector(source.path, QStringLiteral("streets"));
    const bool osm = QString::fromUtf8(dataset->GetDriver()->GetDescription()) == QLatin1String("OSM");
    OGRLayer &layer = streetsLayer(*dataset, source, osm);
    OGRFeatureDefn &defn = *layer.GetLayerDefn();

    StreetNameIndex index;
    int labelField = -1;
    for (const char *candidate : {"name", "street", "street_name", "fullname", "nombre"}) {
        labelField = fieldIndex(defn, QString::fromLatin1(candidate));
        if (labelField >= 0)
            break;
    }
    if (labelField < 0) {
        for (int i = 0; i < defn.GetFieldCount() && labelField < 0; ++i)
            if (defn.GetFieldDefn(i)->GetType() == OFTString)
                labelField = i;
    }
    index.m_hasNames = labelField >= 0;
    if (labelField < 0) {
        const int id = fieldIndex(defn, QStringLiteral("id"));
        if (id >= 0 && (defn.GetFieldDefn(id)->GetType() == OFTInteger || defn.GetFieldDefn(id)->GetType() == OFTInteger64
                        || defn.GetFieldDefn(id)->GetType() == OFTReal))
            labelField = id;
    }
    if (labelField >= 0)
        index.m_labelField = QString::fromUtf8(defn.GetFieldDefn(labelField)->GetNameRef());

    gdal::SpatialReferencePtr srs;
    if (!source.crs.isEmpty()) {
        srs = gdal::spatialReferenceFromUserInput(source.crs, QStringLiteral("--streets-crs"));
    } else {
        const OGRSpatialReference *own = layer.GetSpatialRef();
        if (!own)
            throw PatrolError(QStringLiteral("streets file %1: the layer has no CRS; name one with --streets-crs").arg(source.path));
        srs = gdal::traditionalOrderCopy(*own);
    }
    auto working = gdal::epsg(epsg);
    auto ct = gdal::transformation(*srs, *working, QStringLiteral("streets file %1").arg(source.path));

    const int highway = defn.GetFieldIndex("highway");
    const QSet<QString> excluded =
        RoadTypes::highwayValues(RoadTypes::normalised(source.excludedRoadTypes, QStringLiteral("streets: exclude_road_types")));
    const QSet<QString> paths = RoadTypes::highwayValues(
        QStringList{RoadTypes::name(RoadType::Footway), RoadTypes::name(RoadType::Steps), RoadTypes::name(RoadType::Cycleway)});
    const QSet<QString> platforms = RoadTypes::highwayValues(QStringList{RoadTypes::name(RoadType::Platform)});
    const auto next = [&]() -> OGRFeatureUniquePtr {
        if (!osm)
            return OGRFeatureUniquePtr(layer.GetNextFeature());
        while (true) {
            OGRLayer *belongs = nullptr;
            OGRFeatureUniquePtr f(dataset->GetNextFeature(&belongs, nullptr, nullptr, nullptr));
            if (!f || (belongs == &layer && (highway < 0 || f->IsFieldSetAndNotNull(highway))))
                return f;
        }
    };
    if (osm)
        dataset->ResetReading();
    else
        layer.ResetReading();
    while (OGRFeatureUniquePtr feature = next()) {
        const OGRGeometry *g = feature->GetGeometryRef();
        if (!g || g->IsEmpty() || !isLineType(g->getGeometryType()))
            continue;
        Street street;
        if (highway >= 0 && feature->IsFieldSetAndNotNull(highway)) {
            const QString kind = QString::fromUtf8(feature->GetFieldAsString(highway));
            if (excluded.contains(kind))
                continue;
            street.kind = platforms.contains(kind) ? Kind::Platform : paths.contains(kind) ? Kind::Path : Kind::Road;
        }
        if (index.m_hasNames) {
            if (feature->IsFieldSetAndNotNull(labelField))
                street.label = QString::fromUtf8(feature->GetFieldAsString(labelField)).trimmed();
        } else if (labelField >= 0 && feature->IsFieldSetAndNotNull(labelField)) {
            street.label = QStringLiteral("#%1").arg(feature->GetFieldAsInteger64(labelField));
        } else if (labelField < 0) {
            street.label = QStringLiteral("#%1").arg(feature->GetFID());
        }
        if (wkbFlatten(g->getGeometryType()) == wkbLineString) {
            appendLine(*g->toLineString(), *ct, street.parts, source.path);
        } else {
            for (const OGRLineString *part : *g->toMultiLineString())
                appendLine(*part, *ct, street.parts, source.path);
        }
        if (!street.parts.empty())
            index.m_streets.push_back(std::move(street));
    }
    return index;
}

QString StreetNameIndex::ruleText() const
{
    if (m_hasNames)
        return QStringLiteral("Street: the \"%1\" field of the nearest named street to the cell centre (a road within %2 m before a footway, "
                              "a tram platform only when nothing else is named).")
            .arg(m_labelField)
            .arg(kNearMetres);
    if (!m_labelField.isEmpty())
        return QStringLiteral("Street: the streets layer has no name field; \"#n\" is the \"%1\" of the street nearest to the cell centre.").arg(m_labelField);
    return QStringLiteral("Street: the streets layer has no name field; \"#n\" is the feature id of the street nearest to the cell centre.");
}

double StreetNameIndex::distanceToSegment(QPointF p, QPointF a, QPointF b)
{
    const double dx = b.x() - a.x(), dy = b.y() - a.y();
    const double length2 = dx * dx + dy * dy;
    double t = 0.0;
    if (length2 > 0.0)
        t = std::clamp(((p.x() - a.x()) * dx + (p.y() - a.y()) * dy) / length2, 0.0, 1.0);
    return std::hypot(p.x() - (a.x() + t * dx), p.y() - (a.y() + t * dy));
}

StreetNameIndex::Match StreetNameIndex::nearest(QPointF point) const
{
    // The nearest labelled street of each kind, and the nearest street of all.
    Match road, path, platform, any;
    for (Match *m : {&road, &path, &platform, &any})
        m->distance = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s < m_streets.size(); ++s) {
        const Street &street = m_streets[s];
        double d = std::numeric_limits<double>::infinity();
        for (const auto &part : street.parts)
            for (size_t i = 0; i + 1 < part.size(); ++i)
                d = std::min(d, distanceToSegment(point, part[i], part[i + 1]));
        const auto take = [&](Match &m) {
            if (d < m.distance) {
                m.distance = d;
                m.street = static_cast<int>(s);
            }
        };
        take(any);
        if (street.label.isEmpty())
            continue;
        take(street.kind == Kind::Road ? road : street.kind == Kind::Path ? path : platform);
    }
    Match best;
    if (road.street >= 0 && road.distance <= kNearMetres)
        best = road;
    else if (path.street >= 0 && path.distance <= kNearMetres)
        best = path;
    else if (road.street >= 0 || path.street >= 0)
        best = path.street < 0 || (road.street >= 0 && road.distance <= path.distance) ? road : path;
    else if (platform.street >= 0)
        best = platform;
    else
        best = any;
    if (best.street >= 0)
        best.label = m_streets[static_cast<size_t>(best.street)].label;
    else
        best.distance = 0.0;
    return best;
}

} // namespace patrol
