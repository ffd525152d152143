#pragma once

#include "PolicyAudit.h"
#include "env/EvaluationRunner.h"

#include <cstdint>
#include <vector>

namespace patrol {

class PatrolGraph;

// The audit of recorded patrols: does the plan put police time where the crime is, and can an
// observer predict it? Every metric is a static function on plain vectors, so each can be checked
// by hand; compute() puts them together on one policy's recorded episodes. The counts of §6.3, the
// hits of §6.2 and the visited sets of §6.1 come from CoverageMetrics.
//
// Timelines: patrol i's positions at t = 0..T, the start first, whatever the route kind (a
// post-step route gets its start in front), so the move-based metrics treat every policy alike.
class AuditMetrics
{
public:
    static constexpr int kTopPsi = 3; // the Top 3 % of top3_time_share / top3_crime_share

    // Σ_i Σ_j |x_i − x_j| / (2 n² · mean(x)); 0 when Σ x = 0 or n = 0.
    static double gini(const std::vector<double> &values);
    // Bernasco & Steenbeek (2017): max(1, units / events) · (G − 1) + 1, the Gini measured against
    // the most equal spread `events` visits can have over `units` cells (one each on `events` cells).
    static double generalisedGini(double gini, int64_t units, int64_t events);
    // Points (k / n, share of the k smallest values), k = 0..n; the values are sorted ascending.
    static std::vector<LorenzPoint> lorenzCurve(const std::vector<double> &values);
    // ½ Σ |p − q|.
    static double dissimilarity(const std::vector<double> &p, const std::vector<double> &q);
    // The middle value (the mean of the two middle ones for an even count); none when empty.
    static std::optional<double> median(std::vector<double> values);

    // [N][T+1] positions of one recorded episode, t = 0..T.
    static std::vector<std::vector<int>> timelines(const EpisodeRun &run, RouteKind kind);
    // Mean over patrols i and steps t = 1..T of max_v P[patrol i at v at t], P over the episodes.
    static double positionalPredictability(const std::vector<EpisodeRun> &runs, RouteKind kind, int nodeCount);
    // Mean over the episode pairs of |V_e ∩ V_f| / |V_e ∪ V_f| (V: the §6.1 visited sets); none for
    // fewer than two episodes.
    static std::optional<double> routeOverlap(const std::vector<EpisodeRun> &runs);
    // −Σ_u π_u Σ_w P_uw ln P_uw of the empirical move matrix P_uw = n_uw / n_u over every move
    // t → t+1 of every patrol and episode, with π_u = n_u / Σ n (the share of moves that leave u).
    static double entropyRate(const std::vector<EpisodeRun> &runs, RouteKind kind, int nodeCount);
    // Per cell: the entropy of its return times (the steps between two consecutive times some
    // patrol is on it, within one episode, pooled over episodes); a cell without a return has 0
    // (nothing to guess: once left it stays unwatched). The mean over `cells`.
    static double returnTimeEntropy(const std::vector<EpisodeRun> &runs, RouteKind kind, const std::vector<int> &cells, int steps);
    // The return-time entropy of one cell (see above).
    static double cellReturnTimeEntropy(const std::vector<EpisodeRun> &runs, RouteKind kind, int cell, int steps);

    // Everything on one policy's recorded episodes (routes and visited sets as §6.1 records them).
    // Areas and the feedback loop are added by the caller (AreaLayer::shares, FeedbackLoop::run).
    static PolicyAudit compute(const PatrolGraph &graph, const std::vector<EpisodeRun> &runs, const ScenarioConfig &scenario, RouteKind kind,
                               bool deterministicSingleRun, const QString &name, const AuditSettings &settings = {});
};

} // namespace patrol
