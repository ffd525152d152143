#pragma once

// Shared fixtures of the learning tests (TestTrainer, TestCheckpoint).

#include "CellTable.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolGraph.h"
#include "learn/LearnConfig.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QString>

#include <vector>

namespace patrol::testing {

// A 5 × 8 street grid (40 zone nodes, 4-neighbour streets) with three hotspots in the south-east
// corner: est 120 at the corner, 90 and 60 next to it, 0 elsewhere. The greedy drifts north-west on
// ties (lowest direction code), so from a random start it rarely reaches the corner.
// |C| = 40 ⇒ |Top_3| = 1 (the corner), |Top_5| = 2, |Top_10| = 4, |Top_20| = 8.
inline CellTable hotspotGrid()
{
    const int rows = 5, cols = 8, baseRow = 100, baseCol = 200;
    auto estAt = [&](int r, int c) {
        if (r == 0 && c == cols - 1)
            return 120.0;
        if (r == 0 && c == cols - 2)
            return 90.0;
        if (r == 1 && c == cols - 1)
            return 60.0;
        return 0.0;
    };
    std::vector<GridCell> cells;
    // Node order: row (north) descending, col ascending; r = 0 is the southernmost row.
    for (int r = rows - 1; r >= 0; --r) {
        for (int c = 0; c < cols; ++c) {
            GridCell cell;
            cell.node = static_cast<int>(cells.size());
            cell.row = baseRow + r;
            cell.col = baseCol + c;
            cell.zone = true;
            cell.walkable = true;
            if (r + 1 < rows)
                cell.streetNeighbours.push_back({baseRow + r + 1, baseCol + c});
            if (c > 0)
                cell.streetNeighbours.push_back({baseRow + r, baseCol + c - 1});
            if (c + 1 < cols)
                cell.streetNeighbours.push_back({baseRow + r, baseCol + c + 1});
            if (r > 0)
                cell.streetNeighbours.push_back({baseRow + r - 1, baseCol + c});
            cell.est = estAt(r, c);
            cell.crimes = static_cast<int>(cell.est / 10);
            cells.push_back(cell);
        }
    }
    return CellTable(std::move(cells));
}

// A tiny, fast configuration of the lean preset for tests.
inline LearnConfig tinyLearnConfig(int iterations)
{
    LearnConfig c = LearnConfig::lean();
    c.episodesPerIteration = 32;
    c.epochs = 2;
    c.minibatchSteps = 800;
    c.encoderLayers = {32, 32};
    c.gruSize = 32;
    c.criticLayers = {32, 32};
    c.mixer = ValueMixer::Qmix; // keep the QMIX path covered end to end
    c.mixerEmbedding = 32;
    // The plain algorithm: the lean stabilisers and the first-step schedule have tests of their own.
    c.firstStepEntropyCoeff = -1.0;
    c.firstStepEntropyCoeffFinal = -1.0;
    c.gradClipNorm = 0.0;
    c.klEarlyStop = 0.0;
    c.totalEnvSteps = static_cast<long long>(iterations) * c.episodesPerIteration * 50;
    c.evaluationEvery = 2;
    c.evaluationEpisodes = 20;
    c.checkpointEvery = 1;
    return c;
}

inline TrainerSettings tinySettings(const QString &cellsPath, const QString &runDir, int iterations)
{
    TrainerSettings s;
    s.cellsPath = cellsPath;
    s.runDir = runDir;
    s.scenario.agents = 3;
    s.scenario.lineOfSight = 1;
    s.scenario.start = StartMode::Random;
    s.learn = tinyLearnConfig(iterations);
    s.seed = 7;
    s.threads = 1;
    return s;
}

// Episodes 0..episodes−1 of seed `seed` of a tinySettings run's policy (N = 3, L = 1, sampled;
// post-step routes), straight from TrainedPolicy + EvaluationRunner; `checkpoint` empty:
// runDir/checkpoint.pt.
inline EvaluationResult evaluateTinyRun(const CellTable &cells, const QString &runDir, const QString &checkpoint, StartMode start,
                                        int episodes, uint64_t seed)
{
    const PatrolGraph graph(cells);
    EvaluationRequest request;
    request.scenario.agents = 3;
    request.scenario.lineOfSight = 1;
    request.scenario.start = start;
    request.episodes = episodes;
    request.seed = seed;
    request.routes = RouteKind::PostStep;
    auto policy = TrainedPolicy::load(runDir, checkpoint, request.scenario, graph.observationSize(request.scenario), false);
    return EvaluationRunner::run(graph, request, *policy);
}

} // namespace patrol::testing
