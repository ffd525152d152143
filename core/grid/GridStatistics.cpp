#include "GridStatistics.h"

#include <QJsonArray>

namespace patrol {

QJsonObject GridStatistics::toJson() const
{
    return {
        {QStringLiteral("working_crs"), workingCrs},
        {QStringLiteral("kept_nodes"), keptNodes},
        {QStringLiteral("zone_nodes"), zoneNodes},
        {QStringLiteral("auxiliary_nodes"), auxiliaryNodes},
        {QStringLiteral("edges"), edges},
        {QStringLiteral("walkable_cells"), walkableCells},
        {QStringLiteral("zone_area_km2"), zoneAreaKm2},
        {QStringLiteral("crime_density_per_km2"), crimeDensityPerKm2},
        {QStringLiteral("box_rows"), QJsonArray{boxRowMin, boxRowMax}},
        {QStringLiteral("box_cols"), QJsonArray{boxColMin, boxColMax}},
        {QStringLiteral("crime_points"), crimePoints},
        {QStringLiteral("crimes_kept"), crimesKept},
        {QStringLiteral("crimes_in_zone_nodes"), crimesInZoneNodes},
        {QStringLiteral("crimes_dropped_too_far"), crimesDroppedTooFar},
        {QStringLiteral("crimes_dropped_outside_kept"), crimesDroppedOutsideKept},
        {QStringLiteral("crimes_filtered_out"), crimesFilteredOut},
        {QStringLiteral("crimes_filtered_by_type"), crimesFilteredByType},
        {QStringLiteral("crimes_filtered_by_date"), crimesFilteredByDate},
        {QStringLiteral("crimes_undated"), crimesUndated},
        {QStringLiteral("median_snap_distance_m"), medianSnapDistance},
        {QStringLiteral("max_snap_distance_m"), maxSnapDistance},
        {QStringLiteral("street_features"), streetFeatures},
        {QStringLiteral("street_segments"), streetSegments},
        {QStringLiteral("street_features_skipped"), streetFeaturesSkipped},
        {QStringLiteral("excluded_road_types"), QJsonArray::fromStringList(excludedRoadTypes)},
        {QStringLiteral("street_features_excluded_by_road_type"), streetFeaturesExcludedByRoadType},
        {QStringLiteral("crime_features_skipped"), crimeFeaturesSkipped},
    };
}

GridStatistics GridStatistics::fromJson(const QJsonObject &o)
{
    GridStatistics s;
    const auto i = [&](const char *k, int fallback) { return o.value(QLatin1String(k)).toInt(fallback); };
    const auto d = [&](const char *k, double fallback) { return o.value(QLatin1String(k)).toDouble(fallback); };
    s.workingCrs = o.value(QLatin1String("working_crs")).toString();
    s.keptNodes = i("kept_nodes", 0);
    s.zoneNodes = i("zone_nodes", 0);
    s.auxiliaryNodes = i("auxiliary_nodes", 0);
    s.edges = i("edges", 0);
    s.walkableCells = i("walkable_cells", 0);
    s.zoneAreaKm2 = d("zone_area_km2", 0.0);
    s.crimeDensityPerKm2 = d("crime_density_per_km2", 0.0);
    const QJsonArray rows = o.value(QLatin1String("box_rows")).toArray();
    const QJsonArray cols = o.value(QLatin1String("box_cols")).toArray();
    s.boxRowMin = rows.at(0).toInt();
    s.boxRowMax = rows.at(1).toInt();
    s.boxColMin = cols.at(0).toInt();
    s.boxColMax = cols.at(1).toInt();
    s.crimePoints = i("crime_points", 0);
    s.crimesKept = i("crimes_kept", 0);
    s.crimesInZoneNodes = i("crimes_in_zone_nodes", 0);
    s.crimesDroppedTooFar = i("crimes_dropped_too_far", 0);
    s.crimesDroppedOutsideKept = i("crimes_dropped_outside_kept", 0);
    s.crimesFilteredOut = i("crimes_filtered_out", 0);
    s.crimesFilteredByType = i("crimes_filtered_by_type", 0);
    s.crimesFilteredByDate = i("crimes_filtered_by_date", 0);
    s.crimesUndated = i("crimes_undated", 0);
    s.medianSnapDistance = d("median_snap_distance_m", 0.0);
    s.maxSnapDistance = d("max_snap_distance_m", 0.0);
    s.streetFeatures = i("street_features", 0);
    s.streetSegments = i("street_segments", 0);
    s.streetFeaturesSkipped = i("street_features_skipped", 0);
    for (const QJsonValue &v : o.value(QLatin1String("excluded_road_types")).toArray())
        s.excludedRoadTypes << v.toString();
    s.streetFeaturesExcludedByRoadType = i("street_features_excluded_by_road_type", 0);
    s.crimeFeaturesSkipped = i("crime_features_skipped", 0);
    return s;
}

} // namespace patrol
