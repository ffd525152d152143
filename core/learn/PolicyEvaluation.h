#pragma once

#include "TrainingRecords.h"

#include <cstdint>

namespace patrol {

class PatrolGraph;
class PatrolPolicy;
struct ScenarioConfig;

// Runs `episodes` episodes of a policy in one batch and measures W3/W5/W10/W20 and the entropy
// (model-spec §6): routes of a learned policy are its 50 post-step nodes, without the start node
// (§6.1 [QUIRK]), greedy-style routes include it (includeStart). Episode k's generator is seeded
// from (seed, k), so a periodic evaluation always plays the same start positions.
EvaluationMetrics evaluatePolicy(const PatrolGraph &graph, const ScenarioConfig &scenario, PatrolPolicy &policy,
                                 int episodes, uint64_t seed, bool includeStart = false);

// The greedy baseline of §5 for the scenario: an L = 6 environment, 1 episode from the best start
// (entropy printed 0.00), `episodes` from a random start.
EvaluationMetrics evaluateGreedyBaseline(const PatrolGraph &graph, const ScenarioConfig &scenario, int episodes, uint64_t seed);

// The env seed periodic evaluations use for a training seed (distinct from the rollout seeds).
uint64_t evaluationSeed(uint64_t trainingSeed);

} // namespace patrol
