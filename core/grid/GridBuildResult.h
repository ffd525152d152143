#pragma once

#include "CellTable.h"
#include "GeoData.h"
#include "GridStatistics.h"

#include <QString>
#include <QStringList>

#include <vector>

namespace patrol {

// Everything a grid build produces: the kept-cell table, its statistics, and the input geometry in
// the working CRS (for the map and for exports). crimes[k] and snappedCrimes[k] describe the same
// crime.
struct GridBuildResult
{
    int epsg = 0;              // working CRS, WGS 84 / UTM (grid-rules.md rule a)
    double cellSize = 50.0;    // s, metres
    std::vector<StreetFeature> streets;
    std::vector<CrimeRecord> crimes;
    std::vector<SnappedCrime> snappedCrimes;
    ZonePolygon zone;
    CellTable cells;
    GridStatistics statistics;
    QStringList warnings;      // e.g. "no crime was kept: sigma is zero everywhere"
};

} // namespace patrol
