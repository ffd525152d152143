#pragma once

namespace patrol {

// What the networks need to know about the scenario; checked against a checkpoint on load.
struct ModelShape
{
    int agents = 0;          // N
    int observationSize = 0; // D
    int nodeCount = 0;       // M (normalisation of node ids)
    double maxEst = 0.0;     // largest est (normalisation of the CRIMES box)
    int steps = 50;          // T (normalisation of the VISITS box)
};

} // namespace patrol
