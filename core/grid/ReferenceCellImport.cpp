#include "ReferenceCellImport.h"

#include "Feedback.h"
#include "PatrolError.h"

#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

namespace patrol {

namespace {

struct Record
{
    int lat = 0;
    int lon = 0;
    QString zone;
    bool hasZone = false;
    bool walkable = false;
    std::vector<CellIndex> streetNeighbours;
    double sum = 0.0; // S(x) of §1.8
};

class LineReader
{
public:
    LineReader(const QString &path, int line, const QJsonObject &object) : m_path(path), m_line(line), m_object(object) {}

    [[noreturn]] void fail(const QString &field, const QString &expected) const
    {
        throw PatrolError(QStringLiteral("%1, line %2: field \"%3\" %4").arg(m_path).arg(m_line).arg(field, expected));
    }
    QJsonValue require(const QJsonObject &o, const QString &field, const QString &fullName) const
    {
        const QJsonValue v = o.value(field);
        if (v.isUndefined())
            fail(fullName, QStringLiteral("is missing"));
        return v;
    }
    QJsonValue require(const char *field) const { return require(m_object, QLatin1String(field), QLatin1String(field)); }
    int integer(const QJsonValue &v, const QString &field) const
    {
        const double d = v.toDouble(std::nan(""));
        if (!v.isDouble() || d != std::floor(d) || std::abs(d) > 2147483647.0)
            fail(field, QStringLiteral("must be an integer"));
        return static_cast<int>(d);
    }
    std::vector<CellIndex> pairs(const QJsonValue &v, const QString &field) const
    {
        if (!v.isArray())
            fail(field, QStringLiteral("must be a list of [lat_idx, lon_idx] pairs"));
        std::vector<CellIndex> out;
        for (const QJsonValue &item : v.toArray()) {
            const QJsonArray pair = item.toArray();
            if (!item.isArray() || pair.size() != 2)
                fail(field, QStringLiteral("must be a list of [lat_idx, lon_idx] pairs"));
            out.push_back({integer(pair.at(0), field), integer(pair.at(1), field)});
        }
        return out;
    }
    static QString idText(const QJsonValue &v)
    {
        if (v.isString())
            return v.toString();
        if (v.isDouble())
            return QString::number(v.toDouble(), 'g', 17);
        return {};
    }

private:
    QString m_path;
    int m_line;
    QJsonObject m_object;
};

Record parseRecord(const QString &path, int line, const QJsonObject &object)
{
    const LineReader r(path, line, object);
    Record rec;
    rec.lat = r.integer(r.require("lat_idx"), QStringLiteral("lat_idx"));
    rec.lon = r.integer(r.require("lon_idx"), QStringLiteral("lon_idx"));
    const QJsonValue zone = r.require("zone");
    if (zone.isString() || zone.isDouble()) {
        rec.zone = LineReader::idText(zone);
        rec.hasZone = true;
    } else if (!zone.isNull()) {
        r.fail(QStringLiteral("zone"), QStringLiteral("must be a string, a number or null"));
    }
    const QJsonValue walkable = r.require("walkable");
    if (!walkable.isBool())
        r.fail(QStringLiteral("walkable"), QStringLiteral("must be true or false"));
    rec.walkable = walkable.toBool();
    rec.streetNeighbours = r.pairs(r.require("street_neighbours"), QStringLiteral("street_neighbours"));
    const QJsonValue streets = r.require("streets");
    if (!streets.isArray())
        r.fail(QStringLiteral("streets"), QStringLiteral("must be a list of [street_id, street_type, street_name]"));
    const QJsonValue infoValue = r.require("street_info");
    if (!infoValue.isObject())
        r.fail(QStringLiteral("street_info"), QStringLiteral("must be an object keyed by street id"));
    const QJsonObject info = infoValue.toObject();

    // §1.8, in list order.
    double sum = 0.0;
    for (const QJsonValue &item : streets.toArray()) {
        const QJsonArray street = item.toArray();
        if (!item.isArray() || street.isEmpty())
            r.fail(QStringLiteral("streets"), QStringLiteral("must be a list of [street_id, street_type, street_name]"));
        const QString id = LineReader::idText(street.at(0));
        if (id.isEmpty())
            r.fail(QStringLiteral("streets"), QStringLiteral("has an entry whose street_id is not a string or number"));
        const QJsonValue type = street.size() > 1 ? street.at(1) : QJsonValue(QJsonValue::Null);
        if (type.isNull() || type.isUndefined())
            continue; // OSM-only ways contribute nothing
        const QString base = QStringLiteral("street_info.%1").arg(id);
        const QJsonValue entryValue = r.require(info, id, base);
        if (!entryValue.isObject())
            r.fail(base, QStringLiteral("must be an object"));
        const QJsonObject entry = entryValue.toObject();
        const int inCell = r.integer(r.require(entry, QStringLiteral("points_in_cell"), base + QStringLiteral(".points_in_cell")),
                                     base + QStringLiteral(".points_in_cell"));
        const int totalPoints = r.integer(r.require(entry, QStringLiteral("points_total"), base + QStringLiteral(".points_total")),
                                          base + QStringLiteral(".points_total"));
        if (totalPoints <= 0)
            r.fail(base + QStringLiteral(".points_total"), QStringLiteral("must be a positive integer"));
        const QJsonValue crimesValue = r.require(entry, QStringLiteral("crimes"), base + QStringLiteral(".crimes"));
        if (!crimesValue.isArray())
            r.fail(base + QStringLiteral(".crimes"), QStringLiteral("must be a list of {typology: count} maps"));
        double crimes = 0.0;
        for (const QJsonValue &map : crimesValue.toArray()) {
            if (!map.isObject())
                r.fail(base + QStringLiteral(".crimes"), QStringLiteral("must be a list of {typology: count} maps"));
            const QJsonObject counts = map.toObject();
            for (auto it = counts.begin(); it != counts.end(); ++it)
                crimes += r.integer(it.value(), base + QStringLiteral(".crimes.") + it.key());
        }
        sum += crimes / static_cast<double>(totalPoints) * static_cast<double>(inCell);
    }
    rec.sum = sum;
    return rec;
}

long long key(int lat, int lon)
{
    return (static_cast<long long>(lat) << 32) ^ static_cast<unsigned int>(lon);
}

} // namespace

GridBuildResult ReferenceCellImport::build(const ReferenceCellRequest &request, Feedback *feedback)
{
    if (request.steps <= 0)
        throw PatrolError(QStringLiteral("--steps %1: the shift length must be a positive number of steps").arg(request.steps));
    if (request.zone.isEmpty())
        throw PatrolError(QStringLiteral("--zone-id: a zone id is required with --reference-cells"));
    QFile file(request.path);
    if (!file.exists())
        throw PatrolError(QStringLiteral("reference cell file %1: the file does not exist").arg(request.path));
    if (!file.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("reference cell file %1: the file cannot be read: %2").arg(request.path, file.errorString()));

    std::vector<Record> records;
    std::map<long long, size_t> byIndex;
    int line = 0;
    const qint64 size = std::max<qint64>(1, file.size());
    while (!file.atEnd()) {
        const QByteArray text = file.readLine().trimmed();
        ++line;
        if ((line & 511) == 0 && feedback) {
            if (feedback->isCanceled())
                throw PatrolError(QStringLiteral("canceled"));
            feedback->setProgress(80.0 * static_cast<double>(file.pos()) / static_cast<double>(size));
        }
        if (text.isEmpty())
            continue;
        QJsonParseError error;
        const QJsonDocument document = QJsonDocument::fromJson(text, &error);
        if (!document.isObject())
            throw PatrolError(QStringLiteral("reference cell file %1, line %2: not a JSON object (%3)").arg(request.path).arg(line).arg(error.errorString()));
        const QJsonObject object = document.object();
        if (object.size() == 1 && object.contains(QLatin1String("grid")))
            continue;
        Record rec = parseRecord(request.path, line, object);
        if (!byIndex.emplace(key(rec.lat, rec.lon), records.size()).second)
            throw PatrolError(QStringLiteral("reference cell file %1, line %2: cell (%3, %4) appears twice").arg(request.path).arg(line).arg(rec.lat).arg(rec.lon));
        records.push_back(std::move(rec));
    }

    GridBuildResult result;
    result.cellSize = 50.0;
    GridStatistics &stats = result.statistics;
    stats.workingCrs = QStringLiteral("reference grid");

    // §1.3: the box of the zone's walkable cells, and every stored cell inside it.
    int latMin = std::numeric_limits<int>::max(), latMax = std::numeric_limits<int>::min();
    int lonMin = latMin, lonMax = latMax;
    for (const Record &r : records) {
        if (r.walkable)
            ++stats.walkableCells;
        if (!(r.walkable && r.hasZone && r.zone == request.zone))
            continue;
        latMin = std::min(latMin, r.lat);
        latMax = std::max(latMax, r.lat);
        lonMin = std::min(lonMin, r.lon);
        lonMax = std::max(lonMax, r.lon);
    }
    if (latMin > latMax)
        throw PatrolError(QStringLiteral("reference cell file %1: zone \"%2\" (--zone-id) has no walkable cell").arg(request.path, request.zone));
    stats.boxRowMin = latMin;
    stats.boxRowMax = latMax;
    stats.boxColMin = lonMin;
    stats.boxColMax = lonMax;
    const auto inBoxSet = [&](const CellIndex &c) {
        return c.row >= latMin && c.row <= latMax && c.col >= lonMin && c.col <= lonMax && byIndex.count(key(c.row, c.col)) > 0;
    };

    // §1.4 (membership against the unfiltered box set B, [QUIRK]) and §1.5.
    std::vector<std::pair<GridCell, double>> kept;
    for (const Record &r : records) {
        if (!inBoxSet({r.lat, r.lon}) || !r.walkable || r.streetNeighbours.empty())
            continue;
        if (std::none_of(r.streetNeighbours.begin(), r.streetNeighbours.end(), inBoxSet))
            continue;
        GridCell cell;
        cell.row = r.lat;
        cell.col = r.lon;
        cell.zone = r.hasZone && r.zone == request.zone;
        cell.walkable = true;
        cell.streetNeighbours = r.streetNeighbours;
        std::sort(cell.streetNeighbours.begin(), cell.streetNeighbours.end(), [](const CellIndex &a, const CellIndex &b) { return nodeOrderLess(a, b); });
        cell.streetNeighbours.erase(std::unique(cell.streetNeighbours.begin(), cell.streetNeighbours.end()), cell.streetNeighbours.end());
        // §1.8 [QUIRK] doubling, rounded half to even.
        cell.crimes = static_cast<int>(std::nearbyint(2.0 * r.sum));
        kept.emplace_back(std::move(cell), r.sum);
    }
    std::sort(kept.begin(), kept.end(), [](const auto &a, const auto &b) { return nodeOrderLess(a.first.index(), b.first.index()); });

    // §1.9.
    long long total = 0;
    for (const auto &[cell, sum] : kept)
        total += cell.crimes;
    const double T = static_cast<double>(request.steps);
    std::vector<GridCell> cells;
    cells.reserve(kept.size());
    for (size_t k = 0; k < kept.size(); ++k) {
        GridCell cell = std::move(kept[k].first);
        cell.node = static_cast<int>(k);
        cell.est = total > 0 ? static_cast<double>(cell.crimes) / static_cast<double>(total) * 100.0 * T : 0.0;
        cells.push_back(std::move(cell));
    }
    result.cells = CellTable(std::move(cells));
    stats.keptNodes = result.cells.size();
    stats.zoneNodes = result.cells.zoneNodeCount();
    stats.auxiliaryNodes = result.cells.auxiliaryNodeCount();
    stats.edges = static_cast<int>(result.cells.edges(request.skipEdgesTowardNodeZero).size());
    for (const GridCell &c : result.cells.cells()) {
        stats.crimesKept += c.crimes;
        if (c.zone)
            stats.crimesInZoneNodes += c.crimes;
    }
    stats.crimePoints = stats.crimesKept;
    if (total == 0)
        result.warnings << QStringLiteral("no crime was kept: sigma is zero everywhere");
    if (feedback)
        feedback->setProgress(100.0);
    return result;
}

} // namespace patrol
