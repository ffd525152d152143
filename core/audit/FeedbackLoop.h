#pragma once

#include "env/EvaluationRunner.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <functional>
#include <vector>

namespace patrol {

class CellTable;
class Feedback;
class PatrolGraph;

// The feedback loop of Ensign et al. (FAT* 2018): what happens when tomorrow's σ is estimated only
// from the crimes today's patrols saw.
struct FeedbackSettings
{
    int rounds = 10;                       // R
    QString policy = QStringLiteral("greedy"); // the planner kind that re-plans each round
    uint64_t seed = 1;
    int crimesPerRound = 0;                // K; 0 = the crimes the cells record in the zone (at least 1)

    QJsonObject toJson() const;
};

// The recorded episodes of one planned shift, as §6.1 records them.
struct PlannedShift
{
    std::vector<EpisodeRun> runs;
    RouteKind routes = RouteKind::PostStep;
};

// Plans one shift on a graph whose σ is the round's estimate. Pluggable: the greedy here, a planner
// elsewhere; seed is the round's (settings.seed + round).
using FeedbackPlanner = std::function<PlannedShift(const PatrolGraph &estimated, uint64_t seed)>;

struct FeedbackResult
{
    FeedbackSettings settings;
    int crimesPerRound = 0;              // K used
    std::vector<double> drift;           // [R + 1] total variation of the estimate from the true map, round 0 first
    std::vector<double> driftCorrected;  // the same with Ensign et al.'s acceptance correction

    double finalDrift() const { return drift.empty() ? 0.0 : drift.back(); }
    double finalDriftCorrected() const { return driftCorrected.empty() ? 0.0 : driftCorrected.back(); }
    // rounds, policy, seed, crimes_per_round, drift, drift_corrected, final_drift, final_drift_corrected
    QJsonObject toJson() const;
};

// Simulates R rounds. The true map is q = est / Σ_C est of the cells. The estimate starts as the
// true map with the weight of one round (w = K·q: the history that made today's σ). Each round:
//   1. the patrols of the round are planned on the estimate (round 1 may be given: the audited
//      policy's own shift on today's σ, which is the true map);
//   2. K crimes happen, each on a zone cell drawn from q;
//   3. a crime is observed when its cell is in the shift's visited set (§6.1); with the correction
//      an observed crime on cell i is kept with probability (1 − p_i) / max_j (1 − p_j), p the
//      shift's patrol share (§6.3 counts);
//   4. w += the kept crimes, and drift = ½ Σ_C |w / Σ w − q|.
// Both arms (without and with the correction) see the same crimes. Every draw comes from
// mt19937_64 seeded with seed_seq{seed, round, stream}, so the same settings give the same drift.
class FeedbackLoop
{
public:
    // The greedy of model-spec §5 (PolicyChoice::greedy: L = 6, start + 50 route entries), one
    // episode per round.
    static FeedbackPlanner greedyPlanner(const ScenarioConfig &scenario);

    // ½ Σ |a / Σ a − b / Σ b| (0 when either sums to 0).
    static double totalVariation(const std::vector<double> &a, const std::vector<double> &b);
    // (1 − p_i) / max_j (1 − p_j) for each entry of p; all 1 when every p_j is 1.
    static std::vector<double> acceptanceProbabilities(const std::vector<double> &patrolShare);

    // Throws PatrolError for R < 1, K < 0 or cells without crime weight in the zone; "cancelled"
    // when feedback is cancelled.
    static FeedbackResult run(const CellTable &cells, bool skipEdgesTowardNodeZero, const FeedbackPlanner &planner, const FeedbackSettings &settings,
                              const PlannedShift *firstShift = nullptr, Feedback *feedback = nullptr);
};

} // namespace patrol
