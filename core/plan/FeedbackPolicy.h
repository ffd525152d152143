#pragma once

#include "audit/FeedbackLoop.h"
#include "plan/PlanConfig.h"

#include <QStringList>

namespace patrol {

// The policy kinds that re-plan each round of the feedback loop (FeedbackSettings::policy, the
// CLI's and the Audit dock's --feedback-policy):
//   greedy   model-spec §5's greedy (FeedbackLoop::greedyPlanner);
//   planner  PatrolPlanner's walks on the round's estimate: the most estimated crime (σ) in
//            the Top 20 % cells, counted as the audited routes count (with or without starts).
class FeedbackPolicy
{
public:
    static QStringList names(); // "greedy", "planner"
    // Throws PatrolError naming --feedback-policy for any other name.
    static void checkName(const QString &name);
    static FeedbackPlanner planner(const QString &name, const ScenarioConfig &scenario, RouteKind routes);
    // The planner's settings for one round: iteration-bound (the same seed gives the same walks),
    // no upper bound (the loop needs walks, not a proof).
    static PlanConfig planConfig(RouteKind routes);

    static constexpr int kPlannerPsi = 20;
};

} // namespace patrol
