#pragma once

#include "PlanConfig.h"
#include "PlanResult.h"
#include "env/EvaluationRunner.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>

#include <cstdint>
#include <vector>

namespace patrol {

class Feedback;
class PatrolGraph;
class PlanInstance;

// One planning job: one ψ, objective and convention, for the episodes of a scenario.
struct PlanRequest
{
    ScenarioConfig scenario;   // N, T and the start mode (best, random, hybrid)
    PlanConfig plan;
    int episodes = 1;          // S; the starts of episode k are those of `patrol evaluate --seed seed` (ignored when starts is given)
    uint64_t seed = 1;         // episode k's starts come from std::mt19937_64(seed + k), as in EvaluationRunner
    std::vector<std::vector<int>> starts; // optional: start nodes per episode, N each

    int episodeCount() const { return starts.empty() ? episodes : static_cast<int>(starts.size()); }
    QJsonObject toJson() const;
};

// Every episode's plan and the same walks replayed through the environment.
struct PlanReport
{
    PlanRequest request;
    std::vector<PlanResult> plans;  // one per episode
    EvaluationResult evaluation;    // policy "planner": the runs (the `patrol evaluate --runs` format) and coverage metrics
    double topEst = 0.0;            // Σ est of Top_ψ (the denominator of bound_W under sigma)

    double meanValue() const;
    double meanCovered() const;
    double meanW() const;           // = evaluation's unrounded W_ψ (mean per-episode fraction)
    double meanBound() const;
    double meanBoundW() const;
    double gap() const;             // (mean bound − mean value) / mean bound
    bool allOptimal() const;
    double seconds() const;         // all plans together
    PlanBoundKind boundKind() const; // B1 when any episode's bound is B1
    // The keys of `patrol plan --json` for this ψ: the means, and "per_episode" arrays when
    // there is more than one episode.
    QJsonObject toJson() const;
};

// Near-optimal deterministic patrol walks and an upper bound on what any walks can cover.
//
//     PlanRequest request;                       // scenario: N, T, start mode
//     request.plan.psi = 10;                     // objective, convention, time cap, seed
//     PlanReport report = PatrolPlanner::plan(graph, request, &feedback);
//     report.plans[0].value, .bound, .gap, .optimal, .walks
//     report.evaluation.runsJson()               // replay, report and export read this
//
// For one episode: the Team Orienteering search (TeamOrienteeringSearch) on shortest paths
// between the starts and Top_ψ, B0, and where B0 is not met the Lagrangian ng-route bound B1
// (NgRouteBound). Every walk is then stepped by the environment itself (EvaluationRunner, so its
// transition and mask) and its coverage recounted with CoverageMetrics::topCovered; a walk that
// the environment plays differently throws PatrolError.
class PatrolPlanner
{
public:
    static PlanReport plan(const PatrolGraph &graph, const PlanRequest &request, Feedback *feedback = nullptr);

    // One plan from given starts (not yet replayed by the environment).
    static PlanResult planStarts(const PatrolGraph &graph, const std::vector<int> &starts, int steps, const PlanConfig &config,
                                 Feedback *feedback = nullptr);

    // The start nodes of episodes 0..S-1 exactly as EvaluationRunner draws them (the environment's reset).
    static std::vector<std::vector<int>> episodeStarts(const PatrolGraph &graph, const ScenarioConfig &scenario, int episodes, uint64_t seed);

    static RouteKind routeKind(PlanConvention convention);

    // B0 of an instance: the start prize plus the largest reachable prizes, no more of them than
    // the patrols have steps.
    static double trivialBound(const PlanInstance &instance);

    // The environment plays walks[k][i] (positions t = 1..T of patrol i in episode k) from
    // starts[k], under the policy name `name`; throws PatrolError when it plays any walk differently.
    static EvaluationResult replayWalks(const PatrolGraph &graph, const ScenarioConfig &scenario, RouteKind routes,
                                        const std::vector<std::vector<int>> &starts, const std::vector<std::vector<std::vector<int>>> &walks,
                                        const QString &name, uint64_t seed);
};

} // namespace patrol
