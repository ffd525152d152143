#include "PatrolPlanner.h"

#include "Feedback.h"
#include "NgRouteBound.h"
#include "PatrolError.h"
#include "PlanInstance.h"
#include "ScriptedPolicy.h"
#include "TeamOrienteeringSearch.h"
#include "env/BatchedPatrolEnv.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"

#include <QElapsedTimer>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <functional>

namespace patrol {

QJsonObject PlanRequest::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("scenario"), scenario.toJson());
    o.insert(QStringLiteral("plan"), plan.toJson());
    o.insert(QStringLiteral("episodes"), episodeCount());
    o.insert(QStringLiteral("seed"), QString::number(seed));
    o.insert(QStringLiteral("given_starts"), !starts.empty());
    return o;
}

namespace {

double meanOf(const std::vector<PlanResult> &plans, const std::function<double(const PlanResult &)> &f)
{
    if (plans.empty())
        return 0.0;
    double sum = 0.0;
    for (const PlanResult &p : plans)
        sum += f(p);
    return sum / static_cast<double>(plans.size());
}

} // namespace

double PlanReport::meanValue() const { return meanOf(plans, [](const PlanResult &p) { return p.value; }); }
double PlanReport::meanCovered() const { return meanOf(plans, [](const PlanResult &p) { return static_cast<double>(p.covered); }); }
double PlanReport::meanW() const { return meanOf(plans, [](const PlanResult &p) { return p.w(); }); }
double PlanReport::meanBound() const { return meanOf(plans, [](const PlanResult &p) { return p.bound; }); }
double PlanReport::meanBoundW() const { return meanOf(plans, [this](const PlanResult &p) { return p.boundW(topEst); }); }
double PlanReport::seconds() const { return meanOf(plans, [](const PlanResult &p) { return p.seconds; }) * static_cast<double>(plans.size()); }

double PlanReport::gap() const
{
    const double b = meanBound();
    return b > 0 ? (b - meanValue()) / b : 0.0;
}

bool PlanReport::allOptimal() const
{
    return std::all_of(plans.begin(), plans.end(), [](const PlanResult &p) { return p.optimal; });
}

PlanBoundKind PlanReport::boundKind() const
{
    return std::any_of(plans.begin(), plans.end(), [](const PlanResult &p) { return p.boundKind == PlanBoundKind::B1; }) ? PlanBoundKind::B1
                                                                                                                       : PlanBoundKind::B0;
}

QJsonObject PlanReport::toJson() const
{
    if (plans.size() == 1) {
        QJsonObject o = plans.front().toJson(topEst);
        o.insert(QStringLiteral("episodes"), 1);
        return o;
    }
    const PlanConfig &c = request.plan;
    QJsonObject o;
    o.insert(QStringLiteral("psi"), c.psi);
    o.insert(QStringLiteral("convention"), planConventionName(c.convention));
    o.insert(QStringLiteral("objective"), planObjectiveName(c.objective));
    o.insert(QStringLiteral("top"), plans.empty() ? 0 : plans.front().topSize);
    o.insert(QStringLiteral("episodes"), static_cast<int>(plans.size()));
    // The means over episodes, under the same keys as a single plan.
    o.insert(QStringLiteral("covered"), meanCovered());
    o.insert(QStringLiteral("W"), meanW());
    if (c.objective == PlanObjective::Sigma)
        o.insert(QStringLiteral("value"), meanValue());
    o.insert(QStringLiteral("bound"), meanBound());
    o.insert(QStringLiteral("bound_W"), meanBoundW());
    o.insert(QStringLiteral("bound_kind"), planBoundKindName(boundKind()));
    o.insert(QStringLiteral("gap"), gap());
    o.insert(QStringLiteral("optimal"), allOptimal());
    o.insert(QStringLiteral("seconds"), seconds());
    QJsonArray covered, w, bound, boundW, kind, gap, optimal, seconds, value;
    for (const PlanResult &p : plans) {
        covered.append(p.covered);
        w.append(p.w());
        value.append(p.value);
        bound.append(p.bound);
        boundW.append(p.boundW(topEst));
        kind.append(planBoundKindName(p.boundKind));
        gap.append(p.gap);
        optimal.append(p.optimal);
        seconds.append(p.seconds);
    }
    QJsonObject per;
    per.insert(QStringLiteral("covered"), covered);
    per.insert(QStringLiteral("W"), w);
    if (c.objective == PlanObjective::Sigma)
        per.insert(QStringLiteral("value"), value);
    per.insert(QStringLiteral("bound"), bound);
    per.insert(QStringLiteral("bound_W"), boundW);
    per.insert(QStringLiteral("bound_kind"), kind);
    per.insert(QStringLiteral("gap"), gap);
    per.insert(QStringLiteral("optimal"), optimal);
    per.insert(QStringLiteral("seconds"), seconds);
    o.insert(QStringLiteral("per_episode"), per);
    return o;
}

RouteKind PatrolPlanner::routeKind(PlanConvention convention)
{
    return convention == PlanConvention::PostStep ? RouteKind::PostStep : RouteKind::StartAndPostStep;
}

std::vector<std::vector<int>> PatrolPlanner::episodeStarts(const PatrolGraph &graph, const ScenarioConfig &scenario, int episodes, uint64_t seed)
{
    BatchedPatrolEnv env(graph, scenario, 1, seed);
    std::vector<std::vector<int>> starts;
    for (int k = 0; k < episodes; ++k) {
        env.reset(k, EnvBuffers{});
        starts.emplace_back(env.positions(), env.positions() + scenario.agents);
    }
    return starts;
}

double PatrolPlanner::trivialBound(const PlanInstance &instance)
{
    // Every reachable prize, but no more nodes than the patrols have steps.
    std::vector<double> reachable;
    for (int k = 0; k < instance.targetCount(); ++k)
        if (instance.reachable(k))
            reachable.push_back(instance.prize(k));
    std::sort(reachable.begin(), reachable.end(), std::greater<>());
    const size_t capacity = static_cast<size_t>(instance.agents()) * static_cast<size_t>(instance.steps());
    double b0 = instance.startPrize();
    for (size_t j = 0; j < reachable.size() && j < capacity; ++j)
        b0 += reachable[j];
    return b0;
}

EvaluationResult PatrolPlanner::replayWalks(const PatrolGraph &graph, const ScenarioConfig &scenario, RouteKind routes,
                                            const std::vector<std::vector<int>> &starts, const std::vector<std::vector<std::vector<int>>> &walks,
                                            const QString &name, uint64_t seed)
{
    const int total = static_cast<int>(walks.size());
    std::vector<std::vector<std::vector<int32_t>>> actions(walks.size());
    for (int k = 0; k < total; ++k)
        for (size_t i = 0; i < walks[static_cast<size_t>(k)].size(); ++i)
            actions[static_cast<size_t>(k)].push_back(
                PlanInstance::actionsFrom(graph, starts[static_cast<size_t>(k)][i], static_cast<int>(i), walks[static_cast<size_t>(k)][i]));
    ScriptedPolicy policy(name, std::move(actions));
    EvaluationRequest replay;
    replay.scenario = scenario;
    replay.episodes = total;
    replay.seed = seed;
    replay.batch = total;
    replay.routes = routes;
    replay.starts = starts;
    EvaluationResult result = EvaluationRunner::run(graph, replay, policy);
    const bool withStart = routes == RouteKind::StartAndPostStep;
    for (int k = 0; k < total; ++k) {
        const EpisodeRun &run = result.runs[static_cast<size_t>(k)];
        const auto &w = walks[static_cast<size_t>(k)];
        for (size_t i = 0; i < w.size(); ++i) {
            const auto &route = run.routes[i];
            if (!std::equal(w[i].begin(), w[i].end(), route.begin() + (withStart ? 1 : 0), route.end()))
                throw PatrolError(QStringLiteral("%1: episode %2: the environment does not play patrol %3's planned walk").arg(name).arg(k).arg(i));
        }
    }
    return result;
}

PlanResult PatrolPlanner::planStarts(const PatrolGraph &graph, const std::vector<int> &starts, int steps, const PlanConfig &config, Feedback *feedback)
{
    config.validate();
    QElapsedTimer clock;
    clock.start();
    const PlanInstance instance(graph, starts, steps, config);
    const int n = instance.agents();

    PlanResult r;
    r.config = config;
    r.topSize = instance.topSize();
    r.starts = starts;
    const bool integral = config.objective == PlanObjective::Top;

    r.b0 = trivialBound(instance);

    // Progress: the search is the first half, the bound the second.
    const auto searchStage = feedback ? feedback->child(0.0, 50.0) : nullptr;
    TeamOrienteeringSearch search(instance, config.seed);
    const TeamOrienteeringSearch::Outcome found = search.run(config.searchIterations, clock, config.seconds * 0.5, r.b0, searchStage.get());
    r.walks = found.walks;
    r.value = found.value;
    r.searchIterations = found.iterations;
    r.timeLimited = found.timeLimited;
    r.bound = r.b0;
    r.boundKind = PlanBoundKind::B0;

    // A σ bound from the subgradient approaches the plan only asymptotically: within 1e-6 (relative) it is met.
    const auto met = [&](double bound) { return r.value >= bound - (integral ? 0.5 : NgRouteBound::kRelativeTolerance * std::max(1.0, bound)); };
    if (!met(r.b0)) {
        const auto boundStage = feedback ? feedback->child(50.0, 100.0) : nullptr;
        NgRouteBound b1(instance, config.ngSize);
        const NgRouteBound::Outcome o = b1.run(r.value - instance.startPrize(), config.boundIterations, integral, clock, config.seconds,
                                               boundStage.get());
        r.b1 = std::min(r.b0, instance.startPrize() + o.bound);
        r.boundIterations = o.iterations;
        r.ngSize = o.ngSize;
        r.timeLimited = r.timeLimited || o.timeLimited;
        if (*r.b1 < r.b0) {
            r.bound = *r.b1;
            r.boundKind = PlanBoundKind::B1;
        }
    }
    r.optimal = met(r.bound);
    if (r.optimal)
        r.bound = r.value; // equal up to rounding
    r.gap = r.bound > 0 ? (r.bound - r.value) / r.bound : 0.0;
    for (int i = 0; i < n; ++i)
        r.actions.push_back(instance.actions(i, r.walks[static_cast<size_t>(i)]));
    r.covered = CoverageMetrics::topCovered(graph, [&] {
                    std::vector<int> visited;
                    if (config.convention == PlanConvention::WithStarts)
                        visited = starts;
                    for (const auto &walk : r.walks)
                        visited.insert(visited.end(), walk.begin(), walk.end());
                    return visited;
                }(), r.topSize).nodes;
    r.seconds = clock.elapsed() / 1000.0;
    return r;
}

PlanReport PatrolPlanner::plan(const PatrolGraph &graph, const PlanRequest &request, Feedback *feedback)
{
    request.plan.validate();
    const ScenarioConfig &scenario = request.scenario;
    scenario.validate(graph.zoneNodeCount());
    const int total = request.episodeCount();
    if (total < 1)
        throw PatrolError(QStringLiteral("--episodes: at least one episode is needed, got %1").arg(total));
    for (size_t k = 0; k < request.starts.size(); ++k) {
        if (static_cast<int>(request.starts[k].size()) != scenario.agents)
            throw PatrolError(QStringLiteral("--starts: episode %1 lists %2 start nodes, expected %3 (one per agent)")
                                  .arg(k)
                                  .arg(request.starts[k].size())
                                  .arg(scenario.agents));
        for (int s : request.starts[k])
            if (s < 0 || s >= graph.nodeCount())
                throw PatrolError(QStringLiteral("--starts: episode %1: node %2 is not a node id 0..%3").arg(k).arg(s).arg(graph.nodeCount() - 1));
    }
    const auto starts = request.starts.empty() ? episodeStarts(graph, scenario, total, request.seed) : request.starts;

    PlanReport report;
    report.request = request;
    const int top = CoverageMetrics::topSize(graph.zoneNodeCount(), request.plan.psi);
    for (int k = 0; k < top; ++k)
        report.topEst += graph.est(graph.zoneNodesByEstDescending()[static_cast<size_t>(k)]);
    for (int k = 0; k < total; ++k) {
        auto stage = feedback ? feedback->child(100.0 * k / total, 100.0 * (k + 1) / total) : nullptr;
        report.plans.push_back(planStarts(graph, starts[static_cast<size_t>(k)], scenario.steps, request.plan, stage.get()));
        if (feedback)
            feedback->setProgress(100.0 * (k + 1) / total);
    }

    // The environment plays the walks: its own transition, mask and recording.
    std::vector<std::vector<std::vector<int>>> walks;
    for (const PlanResult &p : report.plans)
        walks.push_back(p.walks);
    report.evaluation = replayWalks(graph, scenario, routeKind(request.plan.convention), starts, walks, QStringLiteral("planner"), request.seed);
    for (int k = 0; k < total; ++k) {
        PlanResult &p = report.plans[static_cast<size_t>(k)];
        const EpisodeRun &run = report.evaluation.runs[static_cast<size_t>(k)];
        const CoverageMetrics::TopCover cover = CoverageMetrics::topCovered(graph, run.visited, p.topSize);
        const double value = request.plan.objective == PlanObjective::Top ? cover.nodes : cover.est;
        if (cover.nodes != p.covered || std::abs(value - p.value) > 1e-9 * std::max(1.0, value))
            throw PatrolError(QStringLiteral("plan: episode %1: the replayed walks cover %2, the plan says %3").arg(k).arg(value).arg(p.value));
    }
    return report;
}

} // namespace patrol
