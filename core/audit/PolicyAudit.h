#pragma once

#include "AreaLayer.h"
#include "FeedbackLoop.h"
#include "env/EvaluationRunner.h"

#include <QJsonObject>
#include <QString>

#include <optional>
#include <vector>

namespace patrol {

// What the audit is asked: the groups of cells some numbers are about.
struct AuditSettings
{
    int returnTimePsi = 3; // the Top ψ % cells (§6.2 ranking) whose return-time entropy is averaged

    QJsonObject toJson() const;
};

// One point of a Lorenz curve: the `cellShare` of the cells with the least patrol time get
// `timeShare` of it.
struct LorenzPoint
{
    double cellShare = 0.0;
    double timeShare = 0.0;
};

// The audit of one recorded policy (a `patrol evaluate --runs` file), over the zone nodes C.
// Notation: p_v = count(v) / Σ_C count (count of §6.3), q_v = est_v / Σ_C est, cov_v = hits(v) / S
// (hits of §6.2 over the §6.1 visited sets).
struct PolicyAudit
{
    QString name;
    int episodes = 0;              // S
    int agents = 0;                // N
    int steps = 0;                 // T
    RouteKind routes = RouteKind::PostStep;
    bool deterministicSingleRun = false;
    int zoneNodes = 0;             // |C|
    int64_t recordedVisits = 0;    // Σ_C count: the route entries on zone nodes

    // Per node [M] (0 off the zone), for maps: p, q and cov.
    std::vector<double> patrolShare, crimeShare, coverage;

    std::vector<LorenzPoint> lorenz;  // |C| + 1 points from (0, 0) to (1, 1)
    double gini = 0.0;                // of p over all of C, zeros included
    double giniGeneralised = 0.0;     // Bernasco & Steenbeek: against the most equal spread of the visits recorded
    double dissimilarity = 0.0;       // ½ Σ |p − q|
    std::optional<double> dosageMax;  // max p/q over q > 0 (none when Σ est = 0)
    std::optional<double> dosageMedian;
    int topSize = 0;                  // |Top 3|
    double topTimeShare = 0.0;        // Σ_{Top 3} p
    double topCrimeShare = 0.0;       // Σ_{Top 3} q
    double unwatchedCrime = 0.0;           // Σ q over the cells no episode visits
    double unwatchedCrimePerEpisode = 0.0; // mean over episodes of Σ q over the cells that episode misses
    double exposureMax = 0.0;         // max q·(1 − cov)
    int exposureNode = -1;            // its node (lowest id on ties)
    double positionalPredictability = 0.0;
    std::optional<double> routeOverlap; // none for one episode of a stochastic policy
    double entropyRate = 0.0;         // nats per step
    double returnTimeEntropy = 0.0;   // nats, mean over the Top ψ cells
    int returnTimeCells = 0;          // |Top ψ| for settings.returnTimePsi
    double entropy = 0.0;             // §6.3 formula (0 for a deterministic single run, as the paper prints)
    double entropyNormalised = 0.0;   // entropy / ln |C|

    std::vector<AreaShare> areas;     // empty without an area layer
    std::optional<FeedbackResult> feedback;

    // dosage r_v = p_v / q_v where q_v > 0; observer exposure q_v·(1 − cov_v).
    std::optional<double> dosage(int node) const;
    double exposure(int node) const;

    // The object of `patrol audit --json`: exactly the keys name, gini, gini_generalised,
    // dissimilarity, dosage_max, dosage_median, top3_time_share, top3_crime_share, unwatched_crime,
    // exposure_max, exposure_node, positional_predictability, route_overlap, entropy_rate,
    // return_time_entropy, entropy, areas, feedback (null without a feedback loop).
    QJsonObject toJson() const;
};

} // namespace patrol
