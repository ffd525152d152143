#pragma once

#include "env/EvaluationRunner.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <optional>
#include <vector>

namespace patrol {

class PatrolGraph;

// One policy on the plane of coverage against unpredictability: its W_ψ (model-spec §6.2,
// unrounded, over its recorded episodes) beside the audit's positional predictability (the mean
// over patrols and steps of max_v P[patrol at v at t]; 1 for a fixed plan). A mixed strategy
// trades the one for the other; the plot of these points says what each unit costs.
struct TradeOffPoint
{
    QString policy;
    std::optional<double> target;            // the randomised planner's coverage target; none for other policies
    std::array<std::optional<double>, 4> w;  // ψ = 3, 5, 10, 20 (CoverageMetrics::kPsi)
    double predictability = 0.0;

    // From recorded episodes, counted as `routes` says (§6.1).
    static TradeOffPoint of(const PatrolGraph &graph, const std::vector<EpisodeRun> &runs, const ScenarioConfig &scenario, RouteKind routes,
                            bool deterministicSingleRun, const QString &policy);
    // {"policy", "target" (null), "w": {"3": …, "20": …}, "positional_predictability"}
    QJsonObject toJson() const;
};

} // namespace patrol
