#pragma once

#include "GridBuildResult.h"
#include "GridRequest.h"

namespace patrol {

class Feedback;

// Turns streets, crimes and a zone into the kept-cell table (grid-rules.md rules a–j).
// Throws PatrolError for bad input; returns early with an empty result (and throws
// PatrolError "canceled") when the feedback is canceled. feedback may be null.
class GridBuilder
{
public:
    static GridBuildResult build(const GridRequest &request, Feedback *feedback = nullptr);

    // Without a zone: reads the streets and the crimes (when set) for the map, in the UTM zone of
    // the centre of the streets' extent; no cells, no snapping. Lets the analyst see the data and
    // draw a zone on it. Same errors as build() for the data sources.
    static GridBuildResult loadData(const GridRequest &request, Feedback *feedback = nullptr);
};

} // namespace patrol
