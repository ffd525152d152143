#pragma once

#include "GridBuildResult.h"
#include "GridRequest.h"

namespace patrol {

class Feedback;

// Turns streets, crimes and a zone into the kept-cell table (grid-rules.md rules a–j).
// Throws PatrolError for bad input; returns early with an empty result (and throws
// PatrolError "cancelled") when the feedback is cancelled. feedback may be null.
class GridBuilder
{
public:
    static GridBuildResult build(const GridRequest &request, Feedback *feedback = nullptr);
};

} // namespace patrol
