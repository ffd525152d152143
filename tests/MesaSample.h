#pragma once
// The bundled Mesa sample: the GeoDaNet streets and crimes that scripts/setup.sh fetches into
// data/samples/mesa, and our zone (resources/samples/mesa/zone.geojson).

#include "grid/GridRequest.h"
#include "TestPaths.h"

namespace patrol::test {

// The grid request of the sample at the default parameters (50 m cells, T = 50, no snapping).
inline GridRequest mesaSampleRequest()
{
    GridRequest request;
    request.streets.path = TestPaths::sampleData(u"/mesa/streets.shp");
    request.crimes.path = TestPaths::sampleData(u"/mesa/crimes.shp");
    request.zone.path = TestPaths::resources(u"/samples/mesa/zone.geojson");
    return request;
}

} // namespace patrol::test
