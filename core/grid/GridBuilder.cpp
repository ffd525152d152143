#include "GridBuilder.h"

#include "ExactGeometry.h"
#include "Feedback.h"
#include "GdalSupport.h"
#include "PatrolError.h"
#include "RoadTypes.h"

#include <QFile>
#include <QFileInfo>

#include <ogr_api.h>
#include <ogr_geometry.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <map>
#include <unordered_map>

namespace patrol {

namespace {

using gdal::CoordinateTransformationPtr;
using gdal::SpatialReferencePtr;

// ---------------------------------------------------------------------------------------------
// Progress and cancellation

class Progress
{
public:
    explicit Progress(Feedback *feedback) : m_feedback(feedback) {}

    void stage(double from, double to)
    {
        m_from = from;
        m_to = to;
        report(0.0);
    }
    // Fraction 0..1 of the current stage; also the cancellation point.
    void report(double fraction)
    {
        check();
        if (m_feedback)
            m_feedback->setProgress(m_from + (m_to - m_from) * std::clamp(fraction, 0.0, 1.0));
    }
    // Cheap check every 512 iterations.
    void tick(size_t i, size_t n)
    {
        if ((i & 511) == 0)
            report(n ? static_cast<double>(i) / static_cast<double>(n) : 1.0);
    }
    void check() const
    {
        if (m_feedback && (!m_feedback->waitWhilePaused() || m_feedback->isCanceled()))
            throw PatrolError(QStringLiteral("canceled"));
    }

private:
    Feedback *m_feedback = nullptr;
    double m_from = 0.0;
    double m_to = 100.0;
};

// ---------------------------------------------------------------------------------------------
// Cells

inline long long cellKey(int row, int col)
{
    return (static_cast<long long>(row) << 32) ^ static_cast<unsigned int>(col);
}
inline int keyRow(long long key)
{
    return static_cast<int>(key >> 32);
}
inline int keyCol(long long key)
{
    return static_cast<int>(static_cast<std::int32_t>(static_cast<std::uint32_t>(key & 0xffffffffLL)));
}

// The 8 neighbours in node order (row descending, col ascending): bit d of a neighbour mask.
constexpr std::array<std::array<int, 2>, 8> kNeighbourOffsets{{{1, -1}, {1, 0}, {1, 1}, {0, -1}, {0, 1}, {-1, -1}, {-1, 0}, {-1, 1}}};

struct CellState
{
    std::uint8_t neighbours = 0; // rule e, bit d = kNeighbourOffsets[d]
    bool zone = false;           // rule c
};

struct KeyHash
{
    size_t operator()(long long k) const noexcept
    {
        std::uint64_t x = static_cast<std::uint64_t>(k);
        x ^= x >> 33;
        x *= 0xff51afd7ed558ccdULL;
        x ^= x >> 33;
        return static_cast<size_t>(x);
    }
};

using CellMap = std::unordered_map<long long, CellState, KeyHash>;

struct Segment
{
    QPointF a;
    QPointF b;
};

bool isLine(OGRwkbGeometryType type)
{
    const auto flat = wkbFlatten(type);
    return flat == wkbLineString || flat == wkbMultiLineString;
}

bool isPoint(OGRwkbGeometryType type)
{
    const auto flat = wkbFlatten(type);
    return flat == wkbPoint || flat == wkbMultiPoint;
}

OGRLayer *namedLayer(GDALDataset &dataset, const QString &name, const QString &role, const QString &path)
{
    OGRLayer *layer = dataset.GetLayerByName(name.toUtf8().constData());
    if (!layer)
        throw PatrolError(QStringLiteral("%1 file %2: there is no layer \"%3\" (layers: %4)").arg(role, path, name, gdal::layerNames(dataset)));
    return layer;
}

// The layer's CRS, or the one the user named; throws when there is none.
SpatialReferencePtr layerCrs(OGRLayer &layer, const QString &userCrs, const QString &role, const QString &path, const QString &flag)
{
    if (!userCrs.isEmpty())
        return gdal::spatialReferenceFromUserInput(userCrs, flag);
    const OGRSpatialReference *srs = layer.GetSpatialRef();
    if (!srs)
        throw PatrolError(QStringLiteral("%1 file %2, layer \"%3\": the layer has no CRS; name one with %4 (for example %4 EPSG:4326)")
                              .arg(role, path, QString::fromUtf8(layer.GetName()), flag));
    return gdal::traditionalOrderCopy(*srs);
}

int findField(OGRFeatureDefn &defn, const QStringList &candidates)
{
    for (const QString &c : candidates) {
        for (int i = 0; i < defn.GetFieldCount(); ++i) {
            if (QString::fromUtf8(defn.GetFieldDefn(i)->GetNameRef()).compare(c, Qt::CaseInsensitive) == 0)
                return i;
        }
    }
    return -1;
}

int requireField(OGRFeatureDefn &defn, const QString &name, const QString &role, const QString &path, const QString &flag)
{
    const int index = findField(defn, {name});
    if (index < 0) {
        QStringList fields;
        for (int i = 0; i < defn.GetFieldCount(); ++i)
            fields << QString::fromUtf8(defn.GetFieldDefn(i)->GetNameRef());
        throw PatrolError(QStringLiteral("%1 file %2: there is no column \"%3\" (%4); the columns are: %5")
                              .arg(role, path, name, flag, fields.join(QStringLiteral(", "))));
    }
    return index;
}

// Transforms the points in place; throws naming `what` when a point cannot be transformed.
void transformPoints(OGRCoordinateTransformation &ct, std::vector<double> &x, std::vector<double> &y, const QString &what)
{
    if (x.empty())
        return;
    std::vector<int> ok(x.size(), 0);
    gdal::ErrorCapture quiet;
    ct.Transform(x.size(), x.data(), y.data(), nullptr, ok.data());
    for (size_t i = 0; i < x.size(); ++i) {
        if (!ok[i] || !std::isfinite(x[i]) || !std::isfinite(y[i]))
            throw PatrolError(QStringLiteral("%1: a coordinate is out of range for its CRS (it cannot be transformed to the working CRS)").arg(what));
    }
}

// ---------------------------------------------------------------------------------------------
// Zone (rule a, c)

struct LoadedZone
{
    OGRGeometryUniquePtr polygon; // in its own CRS
    SpatialReferencePtr srs;
    QString name;
};

LoadedZone loadZone(const ZoneSource &source)
{
    gdal::ensureRegistered();
    LoadedZone zone;
    QString what;
    if (!source.wkt.isEmpty()) {
        what = QStringLiteral("--zone-wkt");
        zone.srs = gdal::epsg(4326);
        OGRGeometry *geometry = nullptr;
        const QByteArray wkt = source.wkt.toUtf8();
        gdal::ErrorCapture quiet;
        if (OGRGeometryFactory::createFromWkt(wkt.constData(), nullptr, &geometry) != OGRERR_NONE || !geometry)
            throw PatrolError(QStringLiteral("--zone-wkt: \"%1\" is not a WKT geometry (expected e.g. POLYGON((lon lat, ...)) in EPSG:4326)")
                                  .arg(source.wkt.left(60)));
        zone.polygon.reset(geometry);
    } else {
        what = QStringLiteral("zone file %1").arg(source.path);
        auto dataset = gdal::openVector(source.path, QStringLiteral("zone"));
        OGRLayer *layer = nullptr;
        if (!source.layer.isEmpty()) {
            layer = namedLayer(*dataset, source.layer, QStringLiteral("zone"), source.path);
        } else {
            for (OGRLayer *l : dataset->GetLayers()) {
                const auto flat = wkbFlatten(l->GetGeomType());
                if (flat == wkbPolygon || flat == wkbMultiPolygon) {
                    layer = l;
                    break;
                }
            }
            if (!layer && dataset->GetLayerCount() > 0)
                layer = dataset->GetLayer(0);
        }
        if (!layer)
            throw PatrolError(QStringLiteral("zone file %1: it has no layer").arg(source.path));
        zone.srs = layerCrs(*layer, source.crs, QStringLiteral("zone"), source.path, QStringLiteral("--zone-crs"));
        int attribute = -1;
        if (!source.attribute.isEmpty())
            attribute = requireField(*layer->GetLayerDefn(), source.attribute, QStringLiteral("zone"), source.path, QStringLiteral("zone attribute"));
        const int nameField = findField(*layer->GetLayerDefn(), {QStringLiteral("name"), QStringLiteral("zone"), QStringLiteral("id")});
        layer->ResetReading();
        QString firstOtherType;
        gdal::ErrorCapture errors;
        for (auto &feature : *layer) {
            if (attribute >= 0 && QString::fromUtf8(feature->GetFieldAsString(attribute)) != source.value)
                continue;
            OGRGeometry *g = feature->GetGeometryRef();
            if (!g)
                continue;
            const auto flat = wkbFlatten(g->getGeometryType());
            if (flat != wkbPolygon && flat != wkbMultiPolygon) {
                if (firstOtherType.isEmpty())
                    firstOtherType = QString::fromUtf8(OGRGeometryTypeToName(g->getGeometryType()));
                continue;
            }
            zone.polygon.reset(g->clone());
            if (nameField >= 0)
                zone.name = QString::fromUtf8(feature->GetFieldAsString(nameField));
            break;
        }
        if (errors.hasFailure() && !zone.polygon)
            throw PatrolError(QStringLiteral("zone file %1: reading failed: %2").arg(source.path, errors.firstFailure()));
        if (!zone.polygon) {
            if (attribute >= 0)
                throw PatrolError(QStringLiteral("zone file %1: no polygon feature has %2 = \"%3\"").arg(source.path, source.attribute, source.value));
            throw PatrolError(QStringLiteral("zone file %1: the zone is not a polygon (expected a Polygon feature%2)")
                                  .arg(source.path, firstOtherType.isEmpty() ? QString() : QStringLiteral(", found %1").arg(firstOtherType)));
        }
    }

    // Shape checks.
    OGRGeometry *g = zone.polygon.get();
    auto flat = wkbFlatten(g->getGeometryType());
    if (flat == wkbMultiPolygon) {
        auto *multi = g->toMultiPolygon();
        if (multi->getNumGeometries() == 1) {
            zone.polygon.reset(multi->getGeometryRef(0)->clone());
            g = zone.polygon.get();
            flat = wkbPolygon;
        } else if (multi->getNumGeometries() > 1) {
            throw PatrolError(QStringLiteral("%1: the zone has %2 separate parts; expected one polygon").arg(what).arg(multi->getNumGeometries()));
        }
    }
    if (flat != wkbPolygon)
        throw PatrolError(QStringLiteral("%1: the zone is not a polygon (expected a Polygon, got %2)")
                              .arg(what, QString::fromUtf8(OGRGeometryTypeToName(g->getGeometryType()))));
    if (g->IsEmpty())
        throw PatrolError(QStringLiteral("%1: the zone polygon is empty (expected a polygon with a positive area)").arg(what));
    {
        gdal::ErrorCapture quiet;
        if (!g->IsValid())
            throw PatrolError(QStringLiteral("%1: the zone polygon is not valid: it is self-intersecting (expected a simple polygon)").arg(what));
    }
    if (g->toPolygon()->get_Area() <= 0.0)
        throw PatrolError(QStringLiteral("%1: the zone polygon is empty (expected a polygon with a positive area)").arg(what));
    g->assignSpatialReference(nullptr);
    return zone;
}

int utmEpsg(const LoadedZone &zone)
{
    OGRPoint centroid;
    if (zone.polygon->Centroid(&centroid) != OGRERR_NONE)
        throw PatrolError(QStringLiteral("zone: cannot compute the centroid of the zone polygon"));
    auto wgs84 = gdal::epsg(4326);
    auto ct = gdal::transformation(*zone.srs, *wgs84, QStringLiteral("zone"));
    std::vector<double> x{centroid.getX()}, y{centroid.getY()};
    transformPoints(*ct, x, y, QStringLiteral("zone"));
    return gdal::utmEpsg(x[0], y[0]);
}

// ---------------------------------------------------------------------------------------------
// Streets (rule d input)

struct LoadedStreets
{
    std::vector<StreetFeature> features;
    std::vector<Segment> segments; // feature by feature, in layer order (rule h)
    OGREnvelope extent;
    int skipped = 0;               // features without a line geometry
    QString skippedWarning;        // says how many and why, empty when none
    std::map<QString, int> excludedByRoadType; // highway value -> line features left out by the road-type filter
    bool hasHighwayField = false;
};

struct LoadedCrimes
{
    std::vector<CrimeRecord> records;
    int skipped = 0;   // features without a point geometry
    QStringList warnings;
};

// "3 features have no geometry, 2 are GeometryCollection" (counts by reason, first type named).
QString skippedText(int noGeometry, int otherType, const QString &firstOtherType)
{
    QStringList parts;
    if (noGeometry > 0)
        parts << QStringLiteral("%1 have no geometry (null or empty)").arg(noGeometry);
    if (otherType > 0)
        parts << QStringLiteral("%1 have another geometry type (first: %2)").arg(otherType).arg(firstOtherType);
    return parts.join(QStringLiteral(", "));
}

void appendLine(const OGRLineString &line, OGRCoordinateTransformation &ct, StreetFeature &feature, const QString &what)
{
    const int n = line.getNumPoints();
    if (n == 0)
        return;
    std::vector<double> x(static_cast<size_t>(n)), y(static_cast<size_t>(n));
    line.getPoints(x.data(), sizeof(double), y.data(), sizeof(double));
    transformPoints(ct, x, y, what);
    std::vector<QPointF> part;
    part.reserve(x.size());
    for (size_t i = 0; i < x.size(); ++i)
        part.emplace_back(x[i], y[i]);
    feature.parts.push_back(std::move(part));
}

bool isOsm(const gdal::OpenedVector &dataset)
{
    return QString::fromUtf8(dataset->GetDriver()->GetDescription()) == QLatin1String("OSM");
}

// The streets layer: the named one, OSM's `lines`, or the first line layer.
OGRLayer &streetLayer(const gdal::OpenedVector &dataset, const StreetSource &source)
{
    OGRLayer *layer = nullptr;
    if (!source.layer.isEmpty()) {
        layer = namedLayer(*dataset, source.layer, QStringLiteral("streets"), source.path);
    } else if (isOsm(dataset)) {
        layer = namedLayer(*dataset, QStringLiteral("lines"), QStringLiteral("streets"), source.path);
    } else {
        for (OGRLayer *l : dataset->GetLayers()) {
            if (isLine(l->GetGeomType())) {
                layer = l;
                break;
            }
        }
        if (!layer && dataset->GetLayerCount() > 0)
            layer = dataset->GetLayer(0);
    }
    if (!layer)
        throw PatrolError(QStringLiteral("streets file %1: it has no layer").arg(source.path));
    return *layer;
}

// Without a zone (a data preview), the UTM zone of the centre of the streets' extent.
int streetsUtmEpsg(const StreetSource &source)
{
    auto dataset = gdal::openVector(source.path, QStringLiteral("streets"));
    OGRLayer &layer = streetLayer(dataset, source);
    auto srs = layerCrs(layer, source.crs, QStringLiteral("streets"), source.path, QStringLiteral("--streets-crs"));
    OGREnvelope extent;
    if (layer.GetExtent(&extent, TRUE) != OGRERR_NONE)
        throw PatrolError(QStringLiteral("streets file %1: the layer has no extent (is it empty?)").arg(source.path));
    auto wgs84 = gdal::epsg(4326);
    auto ct = gdal::transformation(*srs, *wgs84, QStringLiteral("streets"));
    std::vector<double> x{(extent.MinX + extent.MaxX) / 2.0}, y{(extent.MinY + extent.MaxY) / 2.0};
    transformPoints(*ct, x, y, QStringLiteral("streets"));
    return gdal::utmEpsg(x[0], y[0]);
}

// The road-type filter in the statistics, and a warning when it could not apply.
void recordRoadTypeFilter(const StreetSource &source, const LoadedStreets &streets, GridStatistics &stats, QStringList &warnings);

LoadedStreets loadStreets(const StreetSource &source, const OGRSpatialReference &working, Progress &progress)
{
    auto dataset = gdal::openVector(source.path, QStringLiteral("streets"));
    const bool osm = isOsm(dataset);
    OGRLayer *layer = &streetLayer(dataset, source);
    const QString layerName = QString::fromUtf8(layer->GetName());
    const QString what = QStringLiteral("streets file %1, layer \"%2\"").arg(source.path, layerName);
    // OSM: only highway features; the driver is read through the data set's interleaved
    // GetNextFeature() so that large files do not pile up the other layers' features.
    const int highway = layer->GetLayerDefn()->GetFieldIndex("highway");
    const QSet<QString> excludedHighways =
        RoadTypes::highwayValues(RoadTypes::normalised(source.excludedRoadTypes, QStringLiteral("streets: exclude_road_types")));
    auto srs = layerCrs(*layer, source.crs, QStringLiteral("streets"), source.path, QStringLiteral("--streets-crs"));
    auto ct = gdal::transformation(*srs, working, what);
    const int nameField = findField(*layer->GetLayerDefn(), {QStringLiteral("name"), QStringLiteral("street"), QStringLiteral("street_name"),
                                                             QStringLiteral("fullname"), QStringLiteral("nombre")});

    LoadedStreets out;
    out.hasHighwayField = highway >= 0;
    const GIntBig total = osm ? -1 : layer->GetFeatureCount(FALSE);
    QString otherType;
    int noGeometry = 0, otherGeometry = 0;
    gdal::ErrorCapture errors;
    const auto nextFeature = [&]() -> OGRFeatureUniquePtr {
        if (!osm)
            return OGRFeatureUniquePtr(layer->GetNextFeature());
        while (true) {
            OGRLayer *belongs = nullptr;
            OGRFeatureUniquePtr f(dataset->GetNextFeature(&belongs, nullptr, nullptr, nullptr));
            if (!f || (belongs == layer && (highway < 0 || f->IsFieldSetAndNotNull(highway))))
                return f;
        }
    };
    if (osm)
        dataset->ResetReading();
    else
        layer->ResetReading();
    size_t read = 0;
    while (true) {
        OGRFeatureUniquePtr feature(nextFeature());
        if (errors.hasFailure())
            throw PatrolError(QStringLiteral("%1: reading feature %2 failed (is the file truncated or damaged?): %3")
                                  .arg(what).arg(read + 1).arg(errors.firstFailure()));
        if (!feature)
            break;
        ++read;
        if ((read & 255) == 0)
            progress.report(total > 0 ? static_cast<double>(read) / static_cast<double>(total) : 0.5);
        const OGRGeometry *g = feature->GetGeometryRef();
        if (!g || g->IsEmpty()) {
            ++noGeometry;
            continue;
        }
        if (!isLine(g->getGeometryType())) {
            if (otherType.isEmpty())
                otherType = QString::fromUtf8(OGRGeometryTypeToName(g->getGeometryType()));
            ++otherGeometry;
            continue;
        }
        if (!excludedHighways.isEmpty() && highway >= 0 && feature->IsFieldSetAndNotNull(highway)) {
            const QString kind = QString::fromUtf8(feature->GetFieldAsString(highway));
            if (excludedHighways.contains(kind)) {
                ++out.excludedByRoadType[kind];
                continue;
            }
        }
        StreetFeature street;
        if (nameField >= 0)
            street.name = QString::fromUtf8(feature->GetFieldAsString(nameField));
        if (wkbFlatten(g->getGeometryType()) == wkbLineString) {
            appendLine(*g->toLineString(), *ct, street, what);
        } else {
            for (const OGRLineString *part : *g->toMultiLineString())
                appendLine(*part, *ct, street, what);
        }
        if (street.parts.empty())
            continue;
        for (const auto &part : street.parts) {
            for (const QPointF &p : part)
                out.extent.Merge(p.x(), p.y());
            if (part.size() == 1)
                out.segments.push_back({part[0], part[0]});
            for (size_t i = 1; i < part.size(); ++i)
                out.segments.push_back({part[i - 1], part[i]});
        }
        out.features.push_back(std::move(street));
    }
    if (errors.hasFailure())
        throw PatrolError(QStringLiteral("%1: reading failed (is the file truncated or damaged?): %2").arg(what, errors.firstFailure()));
    if (out.features.empty())
        throw PatrolError(QStringLiteral("%1: the layer has no line features (expected LineString or MultiLineString streets%2)%3")
                              .arg(what, otherType.isEmpty() ? QString() : QStringLiteral(", found %1").arg(otherType),
                                   otherType.contains(QLatin1String("Point")) ? QStringLiteral("; if these are crime points, give them as the crimes")
                                                                             : QString()));
    out.skipped = noGeometry + otherGeometry;
    if (out.skipped > 0)
        out.skippedWarning = QStringLiteral("%1: %2 of %3 features were skipped: %4 (only LineString and MultiLineString are streets)")
                                 .arg(what)
                                 .arg(out.skipped)
                                 .arg(read)
                                 .arg(skippedText(noGeometry, otherGeometry, otherType));
    return out;
}

void recordRoadTypeFilter(const StreetSource &source, const LoadedStreets &streets, GridStatistics &stats, QStringList &warnings)
{
    stats.excludedRoadTypes = RoadTypes::normalised(source.excludedRoadTypes, QStringLiteral("streets: exclude_road_types"));
    stats.streetFeaturesExcludedByRoadType = 0;
    QStringList counts;
    for (const auto &[kind, count] : streets.excludedByRoadType) {
        stats.streetFeaturesExcludedByRoadType += count;
        counts << QStringLiteral("%1 %2").arg(count).arg(kind);
    }
    if (!stats.excludedRoadTypes.isEmpty() && !streets.hasHighwayField)
        warnings << QStringLiteral("streets file %1: no \"highway\" field, so the road types left out (%2) cannot be told apart: every line was kept")
                        .arg(source.path, stats.excludedRoadTypes.join(QStringLiteral(", ")));
}

// ---------------------------------------------------------------------------------------------
// Crimes (rule h input)

const QStringList kXNames{QStringLiteral("x"), QStringLiteral("lon"), QStringLiteral("longitude"), QStringLiteral("lng"),
                          QStringLiteral("long"), QStringLiteral("easting"), QStringLiteral("x_coord"), QStringLiteral("xcoord")};
const QStringList kYNames{QStringLiteral("y"), QStringLiteral("lat"), QStringLiteral("latitude"), QStringLiteral("northing"),
                          QStringLiteral("y_coord"), QStringLiteral("ycoord")};
const QStringList kTypeNames{QStringLiteral("type"), QStringLiteral("crime_type"), QStringLiteral("primary_type"),
                             QStringLiteral("category"), QStringLiteral("offense"), QStringLiteral("offence"),
                             QStringLiteral("typology"), QStringLiteral("tipologia"), QStringLiteral("tipo")};
const QStringList kDateNames{QStringLiteral("datetime"), QStringLiteral("date_time"), QStringLiteral("date"),
                             QStringLiteral("timestamp"), QStringLiteral("occurred"), QStringLiteral("time"), QStringLiteral("fecha")};

bool isCsv(const QString &path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    return suffix == QLatin1String("csv") || suffix == QLatin1String("tsv");
}

QString fieldText(const OGRFeature &feature, int field)
{
    if (field < 0 || !feature.IsFieldSetAndNotNull(field))
        return {};
    const OGRFieldType type = feature.GetFieldDefnRef(field)->GetType();
    if (type == OFTDate || type == OFTDateTime || type == OFTTime) {
        int y, mo, d, h, mi, tz;
        float s;
        feature.GetFieldAsDateTime(field, &y, &mo, &d, &h, &mi, &s, &tz);
        if (type == OFTDate)
            return QString::asprintf("%04d-%02d-%02d", y, mo, d);
        if (type == OFTTime)
            return QString::asprintf("%02d:%02d:%02d", h, mi, static_cast<int>(s));
        return QString::asprintf("%04d-%02d-%02dT%02d:%02d:%02d", y, mo, d, h, mi, static_cast<int>(s));
    }
    return QString::fromUtf8(feature.GetFieldAsString(field));
}

// Physical non-empty lines of a text file after its header line: the rows a CSV should hold when
// no quoted field spans lines.
long long csvDataLines(const QString &path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return -1;
    long long lines = 0;
    while (!file.atEnd())
        if (!file.readLine().trimmed().isEmpty())
            ++lines;
    return std::max(0LL, lines - 1);
}

LoadedCrimes loadCrimes(const CrimeSource &source, const OGRSpatialReference &working, Progress &progress)
{
    LoadedCrimes loaded;
    const bool csv = isCsv(source.path);
    QString xColumn = source.xColumn;
    QString yColumn = source.yColumn;
    QStringList options;
    if (csv) {
        if (source.crs.isEmpty())
            throw PatrolError(QStringLiteral("crimes file %1: a CSV has no CRS; name one with --crimes-crs (for example --crimes-crs EPSG:4326)").arg(source.path));
        // First look at the header to pick the coordinate columns, then let the CSV driver build
        // the points from them.
        auto header = gdal::openVector(source.path, QStringLiteral("crimes"));
        OGRLayer *first = header->GetLayerCount() > 0 ? header->GetLayer(0) : nullptr;
        if (!first)
            throw PatrolError(QStringLiteral("crimes file %1: it has no table").arg(source.path));
        OGRFeatureDefn &defn = *first->GetLayerDefn();
        const auto pick = [&](QString &column, const QStringList &names, const QString &flag, const char *axis) {
            if (!column.isEmpty()) {
                requireField(defn, column, QStringLiteral("crimes"), source.path, flag);
                return;
            }
            const int index = findField(defn, names);
            if (index < 0)
                throw PatrolError(QStringLiteral("crimes file %1: no %2 coordinate column was found (looked for %3); name it with %4")
                                      .arg(source.path, QLatin1String(axis), names.join(QStringLiteral(", ")), flag));
            column = QString::fromUtf8(defn.GetFieldDefn(index)->GetNameRef());
        };
        pick(xColumn, kXNames, QStringLiteral("--crimes-x"), "x");
        pick(yColumn, kYNames, QStringLiteral("--crimes-y"), "y");
        // Every coordinate must be a number: report the first bad row (read as plain text here,
        // before the CSV driver turns the columns into points).
        const int xField = findField(defn, {xColumn});
        const int yField = findField(defn, {yColumn});
        gdal::ErrorCapture errors;
        long long row = 0, firstMultiLineRow = 0;
        const int fieldCount = defn.GetFieldCount();
        for (auto &feature : *first) {
            ++row;
            if ((row & 1023) == 0)
                progress.report(0.0);
            for (int f = 0; f < fieldCount && firstMultiLineRow == 0; ++f)
                if (std::strchr(feature->GetFieldAsString(f), '\n'))
                    firstMultiLineRow = row;
            for (const auto &[field, column, flag] : {std::tuple{xField, xColumn, "--crimes-x"}, std::tuple{yField, yColumn, "--crimes-y"}}) {
                const QString value = QString::fromUtf8(feature->GetFieldAsString(field)).trimmed();
                bool ok = false;
                const double number = value.toDouble(&ok);
                if (!ok || !std::isfinite(number))
                    throw PatrolError(QStringLiteral("crimes file %1, row %2: column \"%3\" (%4) is \"%5\"; expected a number")
                                          .arg(source.path).arg(row).arg(column, QLatin1String(flag), value));
            }
        }
        if (errors.hasFailure())
            throw PatrolError(QStringLiteral("crimes file %1: reading failed: %2").arg(source.path, errors.firstFailure()));
        // A quote that is never closed swallows the lines after it into one field: the rows are
        // gone without an error from the CSV driver.
        const long long lines = csvDataLines(source.path);
        if (lines > row)
            loaded.warnings << QStringLiteral("crimes file %1: %2 data lines but only %3 rows were read; %4 lines were joined into quoted fields%5 "
                                              "(an unbalanced quote?)")
                                   .arg(source.path)
                                   .arg(lines)
                                   .arg(row)
                                   .arg(lines - row)
                                   .arg(firstMultiLineRow > 0 ? QStringLiteral(" starting at row %1").arg(firstMultiLineRow) : QString());
        options << QStringLiteral("X_POSSIBLE_NAMES=%1").arg(xColumn) << QStringLiteral("Y_POSSIBLE_NAMES=%1").arg(yColumn)
                << QStringLiteral("KEEP_GEOM_COLUMNS=YES") << QStringLiteral("AUTODETECT_TYPE=NO");
    }
    auto dataset = gdal::openVector(source.path, QStringLiteral("crimes"), options);
    OGRLayer *layer = nullptr;
    if (!source.layer.isEmpty()) {
        layer = namedLayer(*dataset, source.layer, QStringLiteral("crimes"), source.path);
    } else {
        for (OGRLayer *l : dataset->GetLayers()) {
            if (isPoint(l->GetGeomType())) {
                layer = l;
                break;
            }
        }
        if (!layer && dataset->GetLayerCount() > 0)
            layer = dataset->GetLayer(0);
    }
    if (!layer)
        throw PatrolError(QStringLiteral("crimes file %1: it has no layer").arg(source.path));
    const QString what = QStringLiteral("crimes file %1, layer \"%2\"").arg(source.path, QString::fromUtf8(layer->GetName()));
    auto srs = layerCrs(*layer, source.crs, QStringLiteral("crimes"), source.path, QStringLiteral("--crimes-crs"));
    auto ct = gdal::transformation(*srs, working, what);
    const bool geographic = srs->IsGeographic();

    OGRFeatureDefn &defn = *layer->GetLayerDefn();
    const int typeField = source.typeField.isEmpty()
        ? findField(defn, kTypeNames)
        : requireField(defn, source.typeField, QStringLiteral("crimes"), source.path, QStringLiteral("type field"));
    const int dateField = source.dateField.isEmpty()
        ? findField(defn, kDateNames)
        : requireField(defn, source.dateField, QStringLiteral("crimes"), source.path, QStringLiteral("date field"));

    std::vector<CrimeRecord> &crimes = loaded.records;
    std::vector<double> xs, ys;
    std::vector<long long> rowOf; // data row (1-based) of each point, for messages
    QString otherType;
    int noGeometry = 0, otherGeometry = 0;
    const GIntBig total = layer->GetFeatureCount(FALSE);
    gdal::ErrorCapture errors;
    layer->ResetReading();
    long long row = 0;
    while (true) {
        OGRFeatureUniquePtr feature(layer->GetNextFeature());
        if (errors.hasFailure())
            throw PatrolError(QStringLiteral("%1: reading feature %2 failed (is the file truncated or damaged?): %3")
                                  .arg(what).arg(row + 1).arg(errors.firstFailure()));
        if (!feature)
            break;
        ++row;
        if ((row & 255) == 0)
            progress.report(total > 0 ? static_cast<double>(row) / static_cast<double>(total) : 0.5);
        const OGRGeometry *g = feature->GetGeometryRef();
        if (!g || g->IsEmpty()) {
            ++noGeometry;
            continue;
        }
        if (!isPoint(g->getGeometryType())) {
            if (otherType.isEmpty())
                otherType = QString::fromUtf8(OGRGeometryTypeToName(g->getGeometryType()));
            ++otherGeometry;
            continue;
        }
        const QString type = fieldText(*feature, typeField);
        const QString date = fieldText(*feature, dateField);
        const auto add = [&](const OGRPoint &p) {
            if (p.IsEmpty())
                return;
            if (geographic && (std::abs(p.getX()) > 180.0 || std::abs(p.getY()) > 90.0))
                throw PatrolError(QStringLiteral("%1, row %2: the coordinates (%3, %4) are out of range for a geographic CRS (expected longitude in [-180, 180] and latitude in [-90, 90])")
                                      .arg(what).arg(row).arg(p.getX(), 0, 'g', 12).arg(p.getY(), 0, 'g', 12));
            xs.push_back(p.getX());
            ys.push_back(p.getY());
            rowOf.push_back(row);
            crimes.push_back({QPointF(), type, date});
        };
        if (wkbFlatten(g->getGeometryType()) == wkbPoint) {
            add(*g->toPoint());
        } else {
            for (const OGRPoint *p : *g->toMultiPoint())
                add(*p);
        }
    }
    if (errors.hasFailure())
        throw PatrolError(QStringLiteral("%1: reading failed (is the file truncated or damaged?): %2").arg(what, errors.firstFailure()));
    if (crimes.empty())
        throw PatrolError(QStringLiteral("%1: the layer has no point features (expected Point or MultiPoint crimes%2)")
                              .arg(what, otherType.isEmpty() ? QString() : QStringLiteral(", found %1").arg(otherType)));
    std::vector<int> ok(xs.size(), 0);
    {
        gdal::ErrorCapture quiet;
        ct->Transform(xs.size(), xs.data(), ys.data(), nullptr, ok.data());
    }
    for (size_t i = 0; i < crimes.size(); ++i) {
        if (!ok[i] || !std::isfinite(xs[i]) || !std::isfinite(ys[i]))
            throw PatrolError(QStringLiteral("%1, row %2: the coordinates are out of range for the CRS (they cannot be transformed to the working CRS)")
                                  .arg(what).arg(rowOf[i]));
        crimes[i].position = QPointF(xs[i], ys[i]);
    }
    loaded.skipped = noGeometry + otherGeometry;
    if (loaded.skipped > 0)
        loaded.warnings << QStringLiteral("%1: %2 of %3 features were skipped: %4 (only Point and MultiPoint are crimes)")
                               .arg(what)
                               .arg(loaded.skipped)
                               .arg(row)
                               .arg(skippedText(noGeometry, otherGeometry, otherType));
    return loaded;
}

// ---------------------------------------------------------------------------------------------
// Rule d/e: which cells each street feature touches (closed squares, exact).

void cellsOfSegment(const QPointF &a, const QPointF &b, double s, std::vector<long long> &out)
{
    const double minX = std::min(a.x(), b.x()), maxX = std::max(a.x(), b.x());
    const double minY = std::min(a.y(), b.y()), maxY = std::max(a.y(), b.y());
    // One more column and row on each side: a point on a grid line touches both closed squares.
    const int c0 = static_cast<int>(std::floor(minX / s)) - 1;
    const int c1 = static_cast<int>(std::floor(maxX / s)) + 1;
    const int rMin = static_cast<int>(std::floor(minY / s)) - 1;
    const int rMax = static_cast<int>(std::floor(maxY / s)) + 1;
    const double dx = b.x() - a.x();
    const double dy = b.y() - a.y();
    for (int c = c0; c <= c1; ++c) {
        const double x0 = c * s;
        const double x1 = (c + 1) * s;
        int r0 = rMin, r1 = rMax;
        if (dx != 0.0) {
            // Approximate y range of the segment over this column, widened by one row each side;
            // the exact test below decides.
            const double t0 = std::clamp((x0 - a.x()) / dx, 0.0, 1.0);
            const double t1 = std::clamp((x1 - a.x()) / dx, 0.0, 1.0);
            const double ya = a.y() + t0 * dy;
            const double yb = a.y() + t1 * dy;
            r0 = std::max(rMin, static_cast<int>(std::floor(std::min(ya, yb) / s)) - 1);
            r1 = std::min(rMax, static_cast<int>(std::floor(std::max(ya, yb) / s)) + 1);
        }
        for (int r = r0; r <= r1; ++r) {
            if (exact::segmentIntersectsClosedBox(a, b, x0, r * s, x1, (r + 1) * s))
                out.push_back(cellKey(r, c));
        }
    }
}

CellMap walkableCells(const LoadedStreets &streets, double s, Progress &progress)
{
    CellMap cells;
    cells.reserve(streets.segments.size() * 3);
    std::vector<long long> featureCells;
    const size_t n = streets.features.size();
    for (size_t f = 0; f < n; ++f) {
        progress.tick(f, n);
        featureCells.clear();
        for (const auto &part : streets.features[f].parts) {
            if (part.size() == 1)
                cellsOfSegment(part[0], part[0], s, featureCells);
            for (size_t i = 1; i < part.size(); ++i)
                cellsOfSegment(part[i - 1], part[i], s, featureCells);
        }
        std::sort(featureCells.begin(), featureCells.end());
        featureCells.erase(std::unique(featureCells.begin(), featureCells.end()), featureCells.end());
        for (long long key : featureCells) {
            CellState &state = cells[key];
            const int row = keyRow(key), col = keyCol(key);
            for (size_t d = 0; d < kNeighbourOffsets.size(); ++d) {
                const long long other = cellKey(row + kNeighbourOffsets[d][0], col + kNeighbourOffsets[d][1]);
                if (std::binary_search(featureCells.begin(), featureCells.end(), other))
                    state.neighbours |= static_cast<std::uint8_t>(1u << d);
            }
        }
    }
    return cells;
}

// ---------------------------------------------------------------------------------------------
// Rule h: a uniform grid of segment buckets.

class SegmentIndex
{
public:
    SegmentIndex(const std::vector<Segment> &segments, const OGREnvelope &extent, double bucket)
        : m_segments(segments), m_x0(extent.MinX), m_y0(extent.MinY)
    {
        const double width = extent.MaxX - extent.MinX, height = extent.MaxY - extent.MinY;
        // Keep the bucket count reasonable.
        while ((width / bucket + 1.0) * (height / bucket + 1.0) > 4.0e6)
            bucket *= 2.0;
        m_bucket = bucket;
        m_nx = static_cast<int>(width / bucket) + 1;
        m_ny = static_cast<int>(height / bucket) + 1;
        m_start.assign(static_cast<size_t>(m_nx) * static_cast<size_t>(m_ny) + 1, 0);
        for (int pass = 0; pass < 2; ++pass) {
            std::vector<std::uint32_t> fill;
            if (pass == 1) {
                for (size_t i = 1; i < m_start.size(); ++i)
                    m_start[i] += m_start[i - 1];
                m_items.resize(m_start.back());
                fill.assign(m_start.begin(), m_start.end() - 1);
            }
            for (size_t k = 0; k < m_segments.size(); ++k) {
                const Segment &seg = m_segments[k];
                const int bx0 = column(std::min(seg.a.x(), seg.b.x())), bx1 = column(std::max(seg.a.x(), seg.b.x()));
                const int by0 = row(std::min(seg.a.y(), seg.b.y())), by1 = row(std::max(seg.a.y(), seg.b.y()));
                for (int by = by0; by <= by1; ++by) {
                    for (int bx = bx0; bx <= bx1; ++bx) {
                        const size_t bucketIndex = static_cast<size_t>(by) * static_cast<size_t>(m_nx) + static_cast<size_t>(bx);
                        if (pass == 0)
                            ++m_start[bucketIndex + 1];
                        else
                            m_items[fill[bucketIndex]++] = static_cast<std::uint32_t>(k);
                    }
                }
            }
        }
    }

    struct Nearest
    {
        long long segment = -1;
        double squaredDistance = std::numeric_limits<double>::infinity();
        QPointF point;
    };

    // Rule h on one segment, in exactly the stated operation order.
    static void consider(const QPointF &p, const Segment &seg, long long index, Nearest &best)
    {
        const double abx = seg.b.x() - seg.a.x();
        const double aby = seg.b.y() - seg.a.y();
        const double dot = (p.x() - seg.a.x()) * abx + (p.y() - seg.a.y()) * aby;
        const double length2 = abx * abx + aby * aby;
        double t = length2 > 0.0 ? dot / length2 : 0.0;
        t = std::clamp(t, 0.0, 1.0);
        const double qx = seg.a.x() + t * abx;
        const double qy = seg.a.y() + t * aby;
        const double ex = p.x() - qx;
        const double ey = p.y() - qy;
        const double d2 = ex * ex + ey * ey;
        // Strictly smaller wins; on a tie the segment first in layer order is kept.
        if (d2 < best.squaredDistance || (d2 == best.squaredDistance && index < best.segment)) {
            best.squaredDistance = d2;
            best.segment = index;
            best.point = QPointF(qx, qy);
        }
    }

    // The nearest segment among those whose bounding box meets [p - r, p + r]; every segment
    // within distance r of p is among them.
    Nearest nearestWithin(const QPointF &p, double r) const
    {
        Nearest best;
        const int bx0 = std::max(0, column(p.x() - r)), bx1 = std::min(m_nx - 1, column(p.x() + r));
        const int by0 = std::max(0, row(p.y() - r)), by1 = std::min(m_ny - 1, row(p.y() + r));
        for (int by = by0; by <= by1; ++by) {
            for (int bx = bx0; bx <= bx1; ++bx) {
                const size_t bucketIndex = static_cast<size_t>(by) * static_cast<size_t>(m_nx) + static_cast<size_t>(bx);
                for (std::uint32_t i = m_start[bucketIndex]; i < m_start[bucketIndex + 1]; ++i)
                    consider(p, m_segments[m_items[i]], m_items[i], best);
            }
        }
        return best;
    }

    Nearest nearestAll(const QPointF &p) const
    {
        Nearest best;
        for (size_t k = 0; k < m_segments.size(); ++k)
            consider(p, m_segments[k], static_cast<long long>(k), best);
        return best;
    }

private:
    int column(double x) const
    {
        const double c = std::floor((x - m_x0) / m_bucket);
        return static_cast<int>(std::clamp(c, -1.0, static_cast<double>(m_nx)));
    }
    int row(double y) const
    {
        const double r = std::floor((y - m_y0) / m_bucket);
        return static_cast<int>(std::clamp(r, -1.0, static_cast<double>(m_ny)));
    }

    const std::vector<Segment> &m_segments;
    double m_x0, m_y0, m_bucket = 1.0;
    int m_nx = 1, m_ny = 1;
    std::vector<std::uint32_t> m_start;
    std::vector<std::uint32_t> m_items;
};

double median(std::vector<double> values)
{
    if (values.empty())
        return 0.0;
    std::sort(values.begin(), values.end());
    const size_t n = values.size();
    return n % 2 ? values[n / 2] : (values[n / 2 - 1] + values[n / 2]) / 2.0;
}


} // namespace

GridBuildResult GridBuilder::loadData(const GridRequest &request, Feedback *feedback)
{
    gdal::ensureRegistered();
    Progress progress(feedback);
    if (request.streets.path.isEmpty())
        throw PatrolError(QStringLiteral("streets: no streets file is set"));
    GridBuildResult result;
    result.cellSize = request.parameters.cellSize;
    progress.stage(0, 5);
    result.epsg = streetsUtmEpsg(request.streets);
    auto working = gdal::epsg(result.epsg);
    result.statistics.workingCrs = QStringLiteral("EPSG:%1").arg(result.epsg);
    progress.stage(5, 60);
    LoadedStreets streets = loadStreets(request.streets, *working, progress);
    result.statistics.streetFeatures = static_cast<int>(streets.features.size());
    result.statistics.streetSegments = static_cast<int>(streets.segments.size());
    result.statistics.streetFeaturesSkipped = streets.skipped;
    recordRoadTypeFilter(request.streets, streets, result.statistics, result.warnings);
    if (!streets.skippedWarning.isEmpty())
        result.warnings << streets.skippedWarning;
    result.streets = std::move(streets.features);
    if (!request.crimes.path.isEmpty()) {
        progress.stage(60, 100);
        LoadedCrimes loaded = loadCrimes(request.crimes, *working, progress);
        result.crimes = std::move(loaded.records);
        result.statistics.crimePoints = static_cast<int>(result.crimes.size());
        result.statistics.crimeFeaturesSkipped = loaded.skipped;
        result.warnings << loaded.warnings;
    }
    if (feedback)
        feedback->setProgress(100.0);
    return result;
}

GridBuildResult GridBuilder::build(const GridRequest &request, Feedback *feedback)
{
    gdal::ensureRegistered();
    Progress progress(feedback);
    const GridParameters &params = request.parameters;
    params.validate();
    request.filter.validate(QStringLiteral("crimes"));
    const double s = params.cellSize;

    // Rule a: the zone fixes the working CRS.
    progress.stage(0, 3);
    LoadedZone zone = loadZone(request.zone);
    GridBuildResult result;
    result.cellSize = s;
    result.epsg = utmEpsg(zone);
    auto working = gdal::epsg(result.epsg);
    {
        auto ct = gdal::transformation(*zone.srs, *working, QStringLiteral("zone"));
        gdal::ErrorCapture quiet;
        if (zone.polygon->transform(ct.get()) != OGRERR_NONE)
            throw PatrolError(QStringLiteral("zone: the polygon cannot be transformed to EPSG:%1 (coordinates out of range for its CRS)").arg(result.epsg));
    }
    const OGRPolygon *polygon = zone.polygon->toPolygon();
    result.zone.name = zone.name;
    const auto ringPoints = [](const OGRLinearRing *ring) {
        std::vector<QPointF> points;
        for (const OGRPoint &p : *ring)
            points.emplace_back(p.getX(), p.getY());
        return points;
    };
    result.zone.rings.push_back(ringPoints(polygon->getExteriorRing()));
    for (int i = 0; i < polygon->getNumInteriorRings(); ++i)
        result.zone.rings.push_back(ringPoints(polygon->getInteriorRing(i)));

    GridStatistics &stats = result.statistics;
    stats.workingCrs = QStringLiteral("EPSG:%1").arg(result.epsg);
    stats.zoneAreaKm2 = polygon->get_Area() / 1.0e6;

    progress.stage(3, 30);
    LoadedStreets streets = loadStreets(request.streets, *working, progress);
    stats.streetFeatures = static_cast<int>(streets.features.size());
    stats.streetSegments = static_cast<int>(streets.segments.size());
    stats.streetFeaturesSkipped = streets.skipped;
    recordRoadTypeFilter(request.streets, streets, stats, result.warnings);
    if (!streets.skippedWarning.isEmpty())
        result.warnings << streets.skippedWarning;
    OGREnvelope zoneEnvelope;
    polygon->getEnvelope(&zoneEnvelope);
    if (!zoneEnvelope.Intersects(streets.extent))
        throw PatrolError(QStringLiteral("zone: the zone polygon does not overlap the streets (zone x %1..%2, y %3..%4; streets x %5..%6, y %7..%8 in %9)")
                              .arg(zoneEnvelope.MinX, 0, 'f', 0).arg(zoneEnvelope.MaxX, 0, 'f', 0)
                              .arg(zoneEnvelope.MinY, 0, 'f', 0).arg(zoneEnvelope.MaxY, 0, 'f', 0)
                              .arg(streets.extent.MinX, 0, 'f', 0).arg(streets.extent.MaxX, 0, 'f', 0)
                              .arg(streets.extent.MinY, 0, 'f', 0).arg(streets.extent.MaxY, 0, 'f', 0)
                              .arg(stats.workingCrs));

    progress.stage(30, 45);
    LoadedCrimes loadedCrimes = loadCrimes(request.crimes, *working, progress);
    std::vector<CrimeRecord> crimes = std::move(loadedCrimes.records);
    stats.crimeFeaturesSkipped = loadedCrimes.skipped;
    result.warnings << loadedCrimes.warnings;

    // Rules d, e.
    progress.stage(45, 65);
    CellMap cells = walkableCells(streets, s, progress);
    stats.walkableCells = static_cast<int>(cells.size());

    // Rule c, for the walkable cells (the only ones that can become nodes).
    progress.stage(65, 80);
    {
        OGRPreparedGeometryH prepared = OGRCreatePreparedGeometry(OGRGeometry::ToHandle(zone.polygon.get()));
        if (!prepared)
            throw PatrolError(QStringLiteral("zone: GDAL was built without GEOS; cannot test zone membership"));
        const std::unique_ptr<std::remove_pointer_t<OGRPreparedGeometryH>, void (*)(OGRPreparedGeometryH)> guard(prepared, &OGRDestroyPreparedGeometry);
        size_t i = 0;
        OGRPoint centre;
        for (auto &[key, state] : cells) {
            progress.tick(i++, cells.size());
            centre.setX((keyCol(key) + 0.5) * s);
            centre.setY((keyRow(key) + 0.5) * s);
            state.zone = OGRPreparedGeometryContains(prepared, OGRGeometry::ToHandle(&centre)) != 0;
        }
    }

    // Rule f: the box of the zone's walkable cells.
    int rowMin = std::numeric_limits<int>::max(), rowMax = std::numeric_limits<int>::min();
    int colMin = rowMin, colMax = rowMax;
    for (const auto &[key, state] : cells) {
        if (!state.zone)
            continue;
        rowMin = std::min(rowMin, keyRow(key));
        rowMax = std::max(rowMax, keyRow(key));
        colMin = std::min(colMin, keyCol(key));
        colMax = std::max(colMax, keyCol(key));
    }
    if (rowMin > rowMax)
        throw PatrolError(QStringLiteral("zone: the zone contains no walkable cell (no %1 m cell centre inside the zone lies on a street)").arg(s));
    stats.boxRowMin = rowMin;
    stats.boxRowMax = rowMax;
    stats.boxColMin = colMin;
    stats.boxColMax = colMax;
    const auto inBox = [&](int row, int col) { return row >= rowMin && row <= rowMax && col >= colMin && col <= colMax; };

    // Rule g, i.
    std::vector<GridCell> kept;
    for (const auto &[key, state] : cells) {
        const int row = keyRow(key), col = keyCol(key);
        if (!inBox(row, col))
            continue;
        bool keep = false;
        GridCell cell;
        cell.row = row;
        cell.col = col;
        cell.zone = state.zone;
        cell.walkable = true;
        for (size_t d = 0; d < kNeighbourOffsets.size(); ++d) {
            if (!(state.neighbours & (1u << d)))
                continue;
            const int nr = row + kNeighbourOffsets[d][0], nc = col + kNeighbourOffsets[d][1];
            cell.streetNeighbours.push_back({nr, nc});
            keep = keep || inBox(nr, nc);
        }
        if (keep)
            kept.push_back(std::move(cell));
    }
    std::sort(kept.begin(), kept.end(), [](const GridCell &a, const GridCell &b) { return nodeOrderLess(a.index(), b.index()); });
    for (size_t k = 0; k < kept.size(); ++k)
        kept[k].node = static_cast<int>(k);
    CellTable provisional(kept);

    // Rule h.
    progress.stage(80, 97);
    const double D = params.snapDistance;
    std::vector<SnappedCrime> snapped(crimes.size());
    const bool filtering = request.filter.isActive();
    {
        const SegmentIndex index(streets.segments, streets.extent, std::max(D, 2.0 * s));
        for (size_t i = 0; i < crimes.size(); ++i) {
            progress.tick(i, crimes.size());
            const QPointF p = crimes[i].position;
            SnappedCrime &out = snapped[i];
            if (filtering) {
                const CrimeFilter::Verdict verdict = request.filter.judge(crimes[i]);
                if (verdict != CrimeFilter::Verdict::Accepted) {
                    out.snapped = p;
                    out.fate = CrimeFate::FilteredOut;
                    ++stats.crimesFilteredOut;
                    if (verdict == CrimeFilter::Verdict::OtherType)
                        ++stats.crimesFilteredByType;
                    else if (verdict == CrimeFilter::Verdict::OutsideDates)
                        ++stats.crimesFilteredByDate;
                    else
                        ++stats.crimesUndated;
                    continue;
                }
            }
            if (D == 0.0) {
                out.snapped = p;
                out.snapDistance = 0.0;
            } else {
                // The snap distance is |p - q| (std::hypot); the nearest segment is chosen on the
                // squared distance of rule h.
                auto nearest = index.nearestWithin(p, D);
                const double distance = nearest.segment >= 0 ? std::hypot(p.x() - nearest.point.x(), p.y() - nearest.point.y())
                                                             : std::numeric_limits<double>::infinity();
                if (!(distance <= D)) {
                    nearest = index.nearestAll(p);
                    out.snapped = p;
                    out.snapDistance = std::hypot(p.x() - nearest.point.x(), p.y() - nearest.point.y());
                    out.fate = CrimeFate::TooFarFromStreet;
                    continue;
                }
                out.snapped = nearest.point;
                out.snapDistance = distance;
            }
            const int col = static_cast<int>(std::floor(out.snapped.x() / s));
            const int row = static_cast<int>(std::floor(out.snapped.y() / s));
            if (const auto node = provisional.nodeAt({row, col})) {
                out.node = *node;
                out.fate = CrimeFate::Kept;
                ++kept[static_cast<size_t>(*node)].crimes;
            } else {
                out.fate = CrimeFate::OutsideKeptCells;
            }
        }
    }

    // Rule j.
    progress.stage(97, 100);
    long long total = 0;
    for (const GridCell &c : kept)
        total += c.crimes;
    const double T = static_cast<double>(params.steps);
    for (GridCell &c : kept)
        c.est = total > 0 ? static_cast<double>(c.crimes) / static_cast<double>(total) * 100.0 * T : 0.0;
    result.cells = CellTable(std::move(kept));

    stats.keptNodes = result.cells.size();
    stats.zoneNodes = result.cells.zoneNodeCount();
    stats.auxiliaryNodes = result.cells.auxiliaryNodeCount();
    stats.edges = static_cast<int>(result.cells.edges(false).size());
    stats.crimePoints = static_cast<int>(crimes.size());
    std::vector<double> snappedDistances;
    for (const SnappedCrime &c : snapped) {
        if (c.fate == CrimeFate::FilteredOut)
            continue;
        if (c.fate == CrimeFate::Kept)
            ++stats.crimesKept;
        else if (c.fate == CrimeFate::TooFarFromStreet)
            ++stats.crimesDroppedTooFar;
        else
            ++stats.crimesDroppedOutsideKept;
        if (c.fate == CrimeFate::Kept && result.cells.cell(c.node).zone)
            ++stats.crimesInZoneNodes;
        if (c.fate != CrimeFate::TooFarFromStreet)
            snappedDistances.push_back(c.snapDistance);
    }
    stats.medianSnapDistance = median(snappedDistances);
    stats.maxSnapDistance = snappedDistances.empty() ? 0.0 : *std::max_element(snappedDistances.begin(), snappedDistances.end());
    stats.crimeDensityPerKm2 = stats.zoneAreaKm2 > 0.0 ? stats.crimesInZoneNodes / stats.zoneAreaKm2 : 0.0;
    if (stats.crimesUndated > 0)
        result.warnings << QStringLiteral("%1 of %2 crimes have no readable date (expected yyyy-MM-dd at the start of the date field) and were left out by the date filter")
                               .arg(stats.crimesUndated).arg(stats.crimePoints);
    if (filtering && stats.crimesFilteredOut == stats.crimePoints && stats.crimePoints > 0)
        result.warnings << QStringLiteral("the crime filter leaves out all %1 crimes (%2 by type, %3 by date, %4 undated)")
                               .arg(stats.crimePoints).arg(stats.crimesFilteredByType).arg(stats.crimesFilteredByDate).arg(stats.crimesUndated);
    else if (stats.crimesKept == 0)
        result.warnings << QStringLiteral("no crime was kept (%1 read, %2 farther than %3 m from a street, %4 outside the kept cells): sigma is zero everywhere")
                               .arg(stats.crimePoints).arg(stats.crimesDroppedTooFar).arg(D).arg(stats.crimesDroppedOutsideKept);

    result.streets = std::move(streets.features);
    result.crimes = std::move(crimes);
    result.snappedCrimes = std::move(snapped);
    if (feedback)
        feedback->setProgress(100.0);
    return result;
}

} // namespace patrol
