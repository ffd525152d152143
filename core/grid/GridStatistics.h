#pragma once

#include <QJsonObject>
#include <QString>
#include <QStringList>

namespace patrol {

// The statistics of grid-rules.md ("Statistics to report").
struct GridStatistics
{
    QString workingCrs;           // "EPSG:32612"
    int keptNodes = 0;            // M
    int zoneNodes = 0;            // |C|
    int auxiliaryNodes = 0;
    int edges = 0;                // undirected
    int walkableCells = 0;        // over the whole map
    double zoneAreaKm2 = 0.0;
    double crimeDensityPerKm2 = 0.0; // crimes kept in zone nodes per km² of zone
    int boxRowMin = 0, boxRowMax = 0, boxColMin = 0, boxColMax = 0;
    int crimePoints = 0;
    int crimesKept = 0;
    int crimesInZoneNodes = 0;
    int crimesDroppedTooFar = 0;
    int crimesDroppedOutsideKept = 0;
    int crimesFilteredOut = 0;    // left out by the crime filter (all reasons below)
    int crimesFilteredByType = 0;
    int crimesFilteredByDate = 0;
    int crimesUndated = 0;        // no readable date while a date range was set
    double medianSnapDistance = 0.0;
    double maxSnapDistance = 0.0;
    int streetFeatures = 0;       // line features read (after the OSM highway filter and the road types left out)
    QStringList excludedRoadTypes; // road kinds left out (RoadTypes), empty: none
    int streetFeaturesExcludedByRoadType = 0;
    int streetSegments = 0;
    int streetFeaturesSkipped = 0; // no geometry, empty, or not a line (points, collections, ...)
    int crimeFeaturesSkipped = 0;  // no geometry, empty, or not a point

    QJsonObject toJson() const;
    static GridStatistics fromJson(const QJsonObject &object);
};

} // namespace patrol
