#pragma once

#include "GridBuildResult.h"

#include <QString>

namespace patrol {

class OutputSet;

// Writes the outputs of a grid build. Every file goes through a temporary file in the same folder
// and a rename, so a failed run never leaves a half-written file; errors throw PatrolError.
class GridExport
{
public:
    // A GeoPackage with the layers `cells` (cell squares in the working CRS with node, row, col,
    // zone, crimes, est) and `edges` (lines between the centres of the kept cells, with from/to).
    static void writeGeoPackage(const GridBuildResult &result, const QString &path);
    // The same GeoPackage, written to a temporary file of `outputs` and renamed with the others.
    static void writeGeoPackage(const GridBuildResult &result, const QString &path, OutputSet &outputs);
    // statistics.json's text: the statistics, the cell size and the warnings.
    static QByteArray statisticsJson(const GridBuildResult &result);
    // The statistics (and warnings) as JSON.
    static void writeStatistics(const GridBuildResult &result, const QString &path);
};

} // namespace patrol
