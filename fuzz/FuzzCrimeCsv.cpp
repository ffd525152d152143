// A crimes CSV through the project's own import (GridBuilder::loadData: the studio's Import and
// the first half of patrol grid), beside the real Mesa streets.
#include "FuzzInput.h"

#include "DataPaths.h"
#include "grid/GridBuilder.h"

#include <QFileInfo>

extern "C" int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const QString streets = [] {
        const QString fromEnv = qEnvironmentVariable("PATROL_FUZZ_STREETS");
        return fromEnv.isEmpty() ? patrol::DataPaths::sampleDataDir() + QStringLiteral("/streets.shp") : fromEnv;
    }();
    patrol::GridRequest request;
    request.streets.path = streets;
    request.crimes.path = patrol::fuzz::writeInput(data, size, "crimes.csv");
    request.crimes.crs = QStringLiteral("EPSG:2223"); // the Mesa sample's State Plane (ft), as the seeds are
    patrol::fuzz::expectOnlyPatrolErrors([&] { patrol::GridBuilder::loadData(request); });
    return 0;
}
