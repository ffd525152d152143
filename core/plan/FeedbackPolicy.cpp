#include "FeedbackPolicy.h"

#include "PatrolError.h"
#include "plan/PatrolPlanner.h"

namespace patrol {

QStringList FeedbackPolicy::names()
{
    return {QStringLiteral("greedy"), QStringLiteral("planner")};
}

void FeedbackPolicy::checkName(const QString &name)
{
    if (!names().contains(name))
        throw PatrolError(QStringLiteral("--feedback-policy: expected greedy or planner, got \"%1\"").arg(name));
}

PlanConfig FeedbackPolicy::planConfig(RouteKind routes)
{
    PlanConfig config;
    config.psi = kPlannerPsi;
    config.objective = PlanObjective::Sigma;
    config.convention = routes == RouteKind::StartAndPostStep ? PlanConvention::WithStarts : PlanConvention::PostStep;
    config.boundIterations = 0;
    config.searchIterations = 1000;
    // A cap far above what the iterations take, so that it never decides the walks.
    config.seconds = 120.0;
    return config;
}

FeedbackPlanner FeedbackPolicy::planner(const QString &name, const ScenarioConfig &scenario, RouteKind routes)
{
    checkName(name);
    if (name == QLatin1String("greedy"))
        return FeedbackLoop::greedyPlanner(scenario);
    const PlanConfig config = planConfig(routes);
    return [scenario, config](const PatrolGraph &estimated, uint64_t seed) {
        PlanRequest request;
        request.scenario = scenario;
        request.plan = config;
        request.plan.seed = seed;
        request.seed = seed;
        request.episodes = 1;
        PlanReport report = PatrolPlanner::plan(estimated, request);
        return PlannedShift{std::move(report.evaluation.runs), report.evaluation.routes};
    };
}

} // namespace patrol
