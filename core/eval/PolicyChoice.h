#pragma once

#include "PolicySpec.h"
#include "env/EvaluationRunner.h"
#include "env/PatrolPolicy.h"
#include "env/ScenarioConfig.h"

#include <QString>

#include <cstdint>
#include <memory>

namespace patrol {

class PatrolGraph;

// A policy loaded for one scenario, with the rules of model-spec §5 and §6.1 that come with it.
// Every place that evaluates, traces, studies, replays or reports a policy goes through here, so
// those rules are written once:
//   greedy   the environment always has L = 6, whatever was asked (§5); its routes count the start
//            node (start + 50 nodes);
//   random   the asked L; routes are the 50 post-step nodes (§6.1);
//   trained  the asked L, checked with N, D and T against the checkpoint; sampled unless argmax;
//            routes are the 50 post-step nodes (§6.1).
struct PolicyChoice
{
    std::unique_ptr<PatrolPolicy> policy;
    ScenarioConfig scenario;                 // what the environment runs
    RouteKind routes = RouteKind::PostStep;
    QString method;                          // "Greedy", "Random", "VDPPO", "VDPPO (best)"
    QString losLabel;                        // the comparison table's LoS column: "Greedy" or L

    static PolicyChoice greedy(const ScenarioConfig &requested);
    static PolicyChoice random(const ScenarioConfig &requested);
    // Throws PatrolError naming the run folder or the checkpoint: no such folder, no checkpoint.pt,
    // no best.pt, or a checkpoint of another N, L, D or T.
    static PolicyChoice trained(const PolicySpec &spec, const ScenarioConfig &requested, const PatrolGraph &graph);
    static PolicyChoice resolve(const PolicySpec &spec, const ScenarioConfig &requested, const PatrolGraph &graph);

    // §5/§6.1: a deterministic policy from the best start has a single episode to play.
    int episodesFor(int requested) const;
    // The evaluation of `episodes` episodes (episodesFor) of seed `seed` under these rules.
    EvaluationRequest evaluationRequest(uint64_t seed, int episodes) const;
};

} // namespace patrol
