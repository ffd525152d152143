#pragma once

#include "PatrolPlanner.h"
#include "PlanMixture.h"
#include "audit/TradeOffPoint.h"

#include <QJsonObject>

#include <cstdint>
#include <vector>

namespace patrol {

class Feedback;
class PatrolGraph;

// Settings of the randomised planner: the pool, the constraint and the objective of the mix.
struct RandomisedPlanConfig
{
    std::vector<int> psi{3, 5, 10, 20};  // the ψ whose expected W must reach target × bound
    double target = 0.95;                // fraction of the deterministic planner's bound_W
    int pool = 500;                      // distinct plans wanted
    MixtureObjective objective = MixtureObjective::Predictability;
    PlanConvention convention = PlanConvention::PostStep;
    int candidates = 2;                  // restarts per pool slot; the one sharing least with the pool is kept
    double diversity = 1.0;              // penalty per unit of the mean share of agent-steps already in the pool
    double insertNoise = 0.5;            // TeamOrienteeringSearch::setInsertNoise of every restart
    bool wander = true;                  // spend each plan's spare steps at random (WalkDiversifier), not parked at its last prize
    int searchIterations = 100;          // search rounds of one restart
    int mixtureIterations = 3000;        // primal–dual steps of PlanMixture
    double poolSeconds = 50.0;           // wall-clock cap of the pool (it stops smaller, and says so)

    void validate() const;               // PatrolError naming the field
    QJsonObject toJson() const;
};

struct RandomisedPlanRequest
{
    ScenarioConfig scenario;             // the start mode: best (one set of starts) or random/hybrid (a set per episode)
    RandomisedPlanConfig config;
    int episodes = 100;                  // draws
    uint64_t seed = 1;                   // the pool's searches, the draws and (random starts) the starts
    std::vector<int> starts;             // optional: the one set of starts every episode uses
};

// The mixed strategy from one set of starts: its pool of distinct plans and the distribution.
struct RandomisedStartSet
{
    std::vector<int> starts;                              // [N]
    std::vector<std::vector<std::vector<int>>> pool;      // [P][N][T] distinct plans, replayed by the environment
    std::vector<std::vector<double>> poolW;               // [P][Ψ] W_ψ of each plan, recounted from its replay
    std::vector<double> boundW;                           // [Ψ] the deterministic planner's bound_W from these starts
    MixtureResult mixture;
    int restarts = 0;                                     // searches run for the pool
    bool timeLimited = false;                             // the set's share of the time cap ended its pool

    QJsonObject toJson() const;
};

struct RandomisedPlanReport
{
    RandomisedPlanRequest request;
    // One set of starts for the best start or given starts: every episode draws from it. For
    // random (or hybrid) starts, episode k starts where `patrol evaluate` would start it and draws
    // from set k, a pool of its own.
    std::vector<RandomisedStartSet> sets;
    std::vector<PlanReport> deterministic;                // the deterministic planner, one report per ψ (an episode per set)
    std::vector<double> boundW;                           // [Ψ] its bound_W, the mean over the sets
    std::vector<int> draws;                               // [S] pool index, in the episode's set, of each episode
    EvaluationResult evaluation;                          // policy "randomised planner": the drawn episodes
    double predictability = 0.0;                          // AuditMetrics on evaluation.runs
    double entropyRate = 0.0;                             // AuditMetrics on evaluation.runs
    // The same two on the deterministic plans of the largest ψ (from the best start: its one
    // episode, every shift alike).
    double deterministicPredictability = 0.0, deterministicEntropyRate = 0.0;
    double poolSeconds = 0.0, mixtureSeconds = 0.0, deterministicSeconds = 0.0;

    const RandomisedStartSet &setOf(int episode) const { return sets[sets.size() == 1 ? 0 : static_cast<size_t>(episode)]; }
    int poolSize() const;                                 // plans in all pools
    int restarts() const;                                 // searches run for all pools
    bool poolTimeLimited() const;                         // some set's pool was cut by the time cap
    bool constraintMet() const;                           // in every set
    std::vector<double> expectedCoverage() const;         // [Ψ] mean over the sets of Σ_p w_p c_p,ψ
    std::vector<double> requiredCoverage() const;         // [Ψ] mean over the sets of target × bound
    QJsonObject toJson() const;
};

// A mixed patrol strategy: a pool of distinct near-optimal plans and the distribution over it
// that is least predictable (PlanMixture) while its expected coverage stays ≥ target × bound.
//
// The pool comes from the Team Orienteering search for the largest ψ listed, restarted with
// randomised insertion ties; of each slot's restarts the one that shares least with the pool so
// far (agent i on node v at step t) is kept. With random starts every episode's starts get a pool
// of their own, the `pool` plans and the time cap shared out among them. Every plan, and every drawn episode, is played by the
// environment (PatrolPlanner::replayWalks) and its coverage recounted from the replay.
//
// Episode k of seed S draws its plan with a generator derived from (S, k) by SplitMix64, so it is
// the same draw whatever the episode count.
class RandomisedPlanner
{
public:
    static RandomisedPlanReport plan(const PatrolGraph &graph, const RandomisedPlanRequest &request, Feedback *feedback = nullptr);
    // The distribution and the episodes of `report` again for another coverage target, on the same
    // pool: the points of a coverage–predictability trade-off cost one pool.
    static void remix(const PatrolGraph &graph, RandomisedPlanReport &report, double target);
    // The trade-off of coverage against positional predictability: the deterministic plan (of the
    // largest ψ, every shift alike), then the mixed strategy at each target on `report`'s pool.
    static std::vector<TradeOffPoint> tradeOff(const PatrolGraph &graph, const RandomisedPlanReport &report, const std::vector<double> &targets);

    // SplitMix64's output function (Steele, Lea & Flood 2014).
    static uint64_t splitMix64(uint64_t x);
    // The pool index of episode k: inverse CDF of weights at a uniform from splitMix64(splitMix64(S) + k).
    static int draw(uint64_t seed, int episode, const std::vector<double> &weights);
};

} // namespace patrol
