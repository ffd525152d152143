#include "SyntheticCityConfig.h"

#include "JsonFields.h"
#include "PatrolError.h"

#include <QDate>
#include <QJsonArray>
#include <QJsonValue>

#include <cmath>
#include <set>
#include <utility>

namespace patrol {

namespace {

[[noreturn]] void fail(const char *field, const char *flag, const QString &expected, const QString &got)
{
    throw PatrolError(QStringLiteral("synthetic city: %1 (%2): expected %3, got %4")
                          .arg(QLatin1String(field), QLatin1String(flag), expected, got));
}

void checkInt(long long value, long long lo, long long hi, const char *field, const char *flag)
{
    if (value < lo || value > hi)
        fail(field, flag, QStringLiteral("an integer %1..%2").arg(lo).arg(hi), QString::number(value));
}

void checkNumber(double value, double lo, double hi, const char *field, const char *flag)
{
    if (!std::isfinite(value) || value < lo || value > hi)
        fail(field, flag, QStringLiteral("a number %1..%2").arg(lo).arg(hi), QString::number(value));
}

} // namespace

int SyntheticCityConfig::removedCount() const
{
    if (!removedBlocks.empty())
        return static_cast<int>(removedBlocks.size());
    return static_cast<int>(std::lround(removedFraction * static_cast<double>(blocksX) * static_cast<double>(blocksY)));
}

void SyntheticCityConfig::validate() const
{
    checkInt(blocksX, 1, 1000, "blocks_x", "--blocks-x");
    checkInt(blocksY, 1, 1000, "blocks_y", "--blocks-y");
    checkNumber(blockSpacing, 20.0, 2000.0, "spacing", "--spacing");
    checkNumber(removedFraction, 0.0, 0.5, "removed", "--removed");
    std::set<std::pair<int, int>> seen;
    for (const QPoint &b : removedBlocks) {
        if (b.x() < 0 || b.x() >= blocksX || b.y() < 0 || b.y() >= blocksY)
            fail("removed_blocks", "--removed-block", QStringLiteral("blocks (i, j) with 0 <= i < %1 and 0 <= j < %2").arg(blocksX).arg(blocksY),
                 QStringLiteral("(%1, %2)").arg(b.x()).arg(b.y()));
        if (!seen.insert({b.x(), b.y()}).second)
            fail("removed_blocks", "--removed-block", QStringLiteral("each block once"), QStringLiteral("(%1, %2) twice").arg(b.x()).arg(b.y()));
    }
    if (removedBlocks.size() * 2 > static_cast<size_t>(blocksX) * static_cast<size_t>(blocksY))
        fail("removed_blocks", "--removed-block", QStringLiteral("at most half of the %1 blocks").arg(blocksX * blocksY),
             QString::number(removedBlocks.size()));
    checkInt(hotspots, 0, 1000, "hotspots", "--hotspots");
    checkNumber(hotspotSpread, 1.0, 10000.0, "spread", "--spread");
    checkInt(crimes, 0, 5000000, "crimes", "--crimes");
    checkNumber(backgroundShare, 0.0, 1.0, "background", "--background");
    if (crimeTypes.empty())
        fail("crime_types", "--types", QStringLiteral("at least one crime type"), QStringLiteral("none"));
    for (const CrimeTypeWeight &t : crimeTypes) {
        if (t.type.trimmed().isEmpty())
            fail("crime_types", "--types", QStringLiteral("non-empty type names"), QStringLiteral("\"%1\"").arg(t.type));
        if (!std::isfinite(t.weight) || t.weight <= 0.0)
            fail("crime_types", "--types", QStringLiteral("weights > 0"), QStringLiteral("%1 for \"%2\"").arg(t.weight).arg(t.type));
    }
    checkNumber(hotspotTypeBoost, 1.0, 100.0, "hotspot_type_boost", "--type-boost");
    const QDate from = QDate::fromString(dateFrom, Qt::ISODate);
    const QDate to = QDate::fromString(dateTo, Qt::ISODate);
    if (!from.isValid())
        fail("date_from", "--date-from", QStringLiteral("an ISO date such as 2024-01-01"), QStringLiteral("\"%1\"").arg(dateFrom));
    if (!to.isValid())
        fail("date_to", "--date-to", QStringLiteral("an ISO date such as 2024-12-31"), QStringLiteral("\"%1\"").arg(dateTo));
    if (to < from)
        fail("date_to", "--date-to", QStringLiteral("a date on or after date_from %1").arg(dateFrom), dateTo);
    checkNumber(originX, -1.0e7, 1.0e7, "origin_x", "--origin");
    checkNumber(originY, -2.0e7, 2.0e7, "origin_y", "--origin");
    checkInt(epsg, 1024, 999999, "epsg", "--epsg");
    const double half = 0.5 * std::min(width(), height());
    if (!std::isfinite(zoneMargin) || zoneMargin < 0.0 || zoneMargin >= half)
        fail("zone_margin", "--margin", QStringLiteral("a number 0..%1 (less than half the city's shorter side)").arg(half), QString::number(zoneMargin));
    if (zoneName.trimmed().isEmpty())
        fail("zone_name", "--zone-name", QStringLiteral("a non-empty name"), QStringLiteral("\"\""));
}

QJsonObject SyntheticCityConfig::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("blocks_x"), blocksX);
    o.insert(QStringLiteral("blocks_y"), blocksY);
    o.insert(QStringLiteral("spacing"), blockSpacing);
    o.insert(QStringLiteral("removed"), removedFraction);
    QJsonArray removed;
    for (const QPoint &b : removedBlocks)
        removed.append(QJsonArray{b.x(), b.y()});
    o.insert(QStringLiteral("removed_blocks"), removed);
    o.insert(QStringLiteral("hotspots"), hotspots);
    o.insert(QStringLiteral("spread"), hotspotSpread);
    o.insert(QStringLiteral("crimes"), crimes);
    o.insert(QStringLiteral("background"), backgroundShare);
    QJsonArray types;
    for (const CrimeTypeWeight &t : crimeTypes)
        types.append(QJsonObject{{QStringLiteral("type"), t.type}, {QStringLiteral("weight"), t.weight}});
    o.insert(QStringLiteral("crime_types"), types);
    o.insert(QStringLiteral("hotspot_type_boost"), hotspotTypeBoost);
    o.insert(QStringLiteral("date_from"), dateFrom);
    o.insert(QStringLiteral("date_to"), dateTo);
    // JSON numbers are doubles: the seed is kept exact as a decimal string.
    o.insert(QStringLiteral("seed"), QString::number(seed));
    o.insert(QStringLiteral("origin_x"), originX);
    o.insert(QStringLiteral("origin_y"), originY);
    o.insert(QStringLiteral("epsg"), epsg);
    o.insert(QStringLiteral("zone_margin"), zoneMargin);
    o.insert(QStringLiteral("zone_name"), zoneName);
    return o;
}

SyntheticCityConfig SyntheticCityConfig::fromJson(const QJsonObject &o)
{
    SyntheticCityConfig c;
    const JsonFields f(o, QStringLiteral("synthetic city"));
    c.blocksX = static_cast<int>(f.largeInteger("blocks_x", c.blocksX));
    c.blocksY = static_cast<int>(f.largeInteger("blocks_y", c.blocksY));
    c.blockSpacing = f.number("spacing", c.blockSpacing);
    c.removedFraction = f.number("removed", c.removedFraction);
    const QJsonValue removed = o.value(QLatin1String("removed_blocks"));
    if (!removed.isUndefined() && !removed.isNull()) {
        if (!removed.isArray())
            throw PatrolError(QStringLiteral("synthetic city: field \"removed_blocks\" must be a list of [i, j] pairs"));
        for (const QJsonValue &v : removed.toArray()) {
            const QJsonArray pair = v.toArray();
            if (!v.isArray() || pair.size() != 2 || !pair[0].isDouble() || !pair[1].isDouble())
                throw PatrolError(QStringLiteral("synthetic city: field \"removed_blocks\" must be a list of [i, j] pairs"));
            c.removedBlocks.emplace_back(pair[0].toInt(), pair[1].toInt());
        }
    }
    c.hotspots = static_cast<int>(f.largeInteger("hotspots", c.hotspots));
    c.hotspotSpread = f.number("spread", c.hotspotSpread);
    c.crimes = static_cast<int>(f.largeInteger("crimes", c.crimes));
    c.backgroundShare = f.number("background", c.backgroundShare);
    const QJsonValue types = o.value(QLatin1String("crime_types"));
    if (!types.isUndefined() && !types.isNull()) {
        if (!types.isArray())
            throw PatrolError(QStringLiteral("synthetic city: field \"crime_types\" must be a list of {\"type\", \"weight\"} objects"));
        c.crimeTypes.clear();
        for (const QJsonValue &v : types.toArray()) {
            if (!v.isObject())
                throw PatrolError(QStringLiteral("synthetic city: field \"crime_types\" must be a list of {\"type\", \"weight\"} objects"));
            const QJsonObject t = v.toObject();
            const JsonFields type(t, QStringLiteral("synthetic city"));
            c.crimeTypes.push_back({type.text("type", QString()), type.number("weight", 1.0)});
        }
    }
    c.hotspotTypeBoost = f.number("hotspot_type_boost", c.hotspotTypeBoost);
    c.dateFrom = f.text("date_from", c.dateFrom);
    c.dateTo = f.text("date_to", c.dateTo);
    const QJsonValue seed = o.value(QLatin1String("seed"));
    if (seed.isString()) {
        bool ok = false;
        c.seed = seed.toString().toULongLong(&ok);
        if (!ok)
            throw PatrolError(QStringLiteral("synthetic city: field \"seed\" must be a non-negative integer"));
    } else if (!seed.isUndefined() && !seed.isNull()) {
        const long long s = f.largeInteger("seed", 1);
        if (s < 0)
            throw PatrolError(QStringLiteral("synthetic city: field \"seed\" must be a non-negative integer"));
        c.seed = static_cast<uint64_t>(s);
    }
    c.originX = f.number("origin_x", c.originX);
    c.originY = f.number("origin_y", c.originY);
    c.epsg = static_cast<int>(f.largeInteger("epsg", c.epsg));
    c.zoneMargin = f.number("zone_margin", c.zoneMargin);
    c.zoneName = f.text("zone_name", c.zoneName);
    return c;
}

SyntheticCityConfig SyntheticCityConfig::classroom()
{
    return SyntheticCityConfig{};
}

SyntheticCityConfig SyntheticCityConfig::large()
{
    SyntheticCityConfig c;
    c.blocksX = 82;
    c.blocksY = 82;
    c.blockSpacing = 150.0;
    c.removedFraction = 0.05;
    c.hotspots = 12;
    c.hotspotSpread = 250.0;
    c.crimes = 20000;
    c.backgroundShare = 0.3;
    c.zoneMargin = 75.0;
    c.zoneName = QStringLiteral("Synthetic city (large)");
    return c;
}

} // namespace patrol
