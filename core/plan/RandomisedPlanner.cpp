#include "RandomisedPlanner.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "PlanInstance.h"
#include "TeamOrienteeringSearch.h"
#include "audit/AuditMetrics.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"

#include <QElapsedTimer>
#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <set>

namespace patrol {

void RandomisedPlanConfig::validate() const
{
    if (psi.empty())
        throw PatrolError(QStringLiteral("randomised plan: field \"psi\": expected at least one percentage"));
    for (int p : psi)
        if (p < 1 || p > 100)
            throw PatrolError(QStringLiteral("randomised plan: field \"psi\": expected percentages 1..100, got %1").arg(p));
    if (!(target >= 0.0 && target <= 1.0))
        throw PatrolError(QStringLiteral("randomised plan: field \"target\": expected a fraction 0..1, got %1").arg(target));
    if (pool < 1 || pool > 100000)
        throw PatrolError(QStringLiteral("randomised plan: field \"pool\": expected 1..100000 plans, got %1").arg(pool));
    if (candidates < 1)
        throw PatrolError(QStringLiteral("randomised plan: field \"candidates\": expected an integer >= 1, got %1").arg(candidates));
    if (!(diversity >= 0.0) || !std::isfinite(diversity))
        throw PatrolError(QStringLiteral("randomised plan: field \"diversity\": expected a number >= 0, got %1").arg(diversity));
    if (!(insertNoise >= 0.0) || !std::isfinite(insertNoise))
        throw PatrolError(QStringLiteral("randomised plan: field \"insert_noise\": expected a number >= 0, got %1").arg(insertNoise));
    if (searchIterations < 0)
        throw PatrolError(QStringLiteral("randomised plan: field \"search_iterations\": expected an integer >= 0, got %1").arg(searchIterations));
    if (mixtureIterations < 1)
        throw PatrolError(QStringLiteral("randomised plan: field \"mixture_iterations\": expected an integer >= 1, got %1").arg(mixtureIterations));
    if (!(poolSeconds > 0.0) || !std::isfinite(poolSeconds))
        throw PatrolError(QStringLiteral("randomised plan: field \"pool_seconds\": expected a positive number of seconds, got %1").arg(poolSeconds));
}

QJsonObject RandomisedPlanConfig::toJson() const
{
    QJsonObject o;
    QJsonArray p;
    for (int v : psi)
        p.append(v);
    o.insert(QStringLiteral("psi"), p);
    o.insert(QStringLiteral("target"), target);
    o.insert(QStringLiteral("pool"), pool);
    o.insert(QStringLiteral("objective"), mixtureObjectiveName(objective));
    o.insert(QStringLiteral("convention"), planConventionName(convention));
    o.insert(QStringLiteral("candidates"), candidates);
    o.insert(QStringLiteral("diversity"), diversity);
    o.insert(QStringLiteral("insert_noise"), insertNoise);
    o.insert(QStringLiteral("search_iterations"), searchIterations);
    o.insert(QStringLiteral("mixture_iterations"), mixtureIterations);
    o.insert(QStringLiteral("pool_seconds"), poolSeconds);
    return o;
}

QJsonObject RandomisedPlanReport::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("config"), request.config.toJson());
    o.insert(QStringLiteral("seed"), QString::number(request.seed));
    o.insert(QStringLiteral("episodes"), static_cast<int>(draws.size()));
    QJsonArray s;
    for (int v : starts)
        s.append(v);
    o.insert(QStringLiteral("starts"), s);
    o.insert(QStringLiteral("pool_size"), static_cast<int>(pool.size()));
    o.insert(QStringLiteral("restarts"), restarts);
    o.insert(QStringLiteral("pool_time_limited"), poolTimeLimited);
    o.insert(QStringLiteral("pool_seconds"), poolSeconds);
    o.insert(QStringLiteral("mixture_seconds"), mixtureSeconds);
    o.insert(QStringLiteral("deterministic_seconds"), deterministicSeconds);
    QJsonArray bound, detW, poolW;
    for (double v : boundW)
        bound.append(v);
    for (const PlanReport &r : deterministic)
        detW.append(r.meanW());
    for (const auto &row : this->poolW) {
        QJsonArray a;
        for (double v : row)
            a.append(v);
        poolW.append(a);
    }
    o.insert(QStringLiteral("bound_W"), bound);
    o.insert(QStringLiteral("deterministic_W"), detW);
    o.insert(QStringLiteral("pool_W"), poolW);
    o.insert(QStringLiteral("mixture"), mixture.toJson());
    QJsonArray d;
    for (int v : draws)
        d.append(v);
    o.insert(QStringLiteral("draws"), d);
    o.insert(QStringLiteral("coverage"), evaluation.coverage.toJson());
    o.insert(QStringLiteral("positional_predictability"), predictability);
    o.insert(QStringLiteral("entropy_rate"), entropyRate);
    o.insert(QStringLiteral("deterministic_positional_predictability"), deterministicPredictability);
    o.insert(QStringLiteral("deterministic_entropy_rate"), deterministicEntropyRate);
    return o;
}

uint64_t RandomisedPlanner::splitMix64(uint64_t x)
{
    uint64_t z = x + 0x9e3779b97f4a7c15ULL;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

int RandomisedPlanner::draw(uint64_t seed, int episode, const std::vector<double> &weights)
{
    if (weights.empty())
        throw PatrolError(QStringLiteral("randomised plan: no weights to draw from"));
    const uint64_t bits = splitMix64(splitMix64(seed) + static_cast<uint64_t>(episode));
    const double u = static_cast<double>(bits >> 11) * 0x1.0p-53;
    double cumulative = 0.0;
    int last = 0;
    for (size_t p = 0; p < weights.size(); ++p) {
        if (weights[p] <= 0.0)
            continue;
        last = static_cast<int>(p);
        cumulative += weights[p];
        if (u < cumulative)
            return last;
    }
    return last; // u beyond the rounded total
}

namespace {

std::vector<int> visitedOf(const std::vector<int> &starts, const std::vector<std::vector<int>> &walks, bool withStarts)
{
    std::vector<int> visited;
    if (withStarts)
        visited = starts;
    for (const auto &walk : walks)
        visited.insert(visited.end(), walk.begin(), walk.end());
    return visited;
}

} // namespace

RandomisedPlanReport RandomisedPlanner::plan(const PatrolGraph &graph, const RandomisedPlanRequest &request, Feedback *feedback)
{
    const RandomisedPlanConfig &config = request.config;
    config.validate();
    const ScenarioConfig &scenario = request.scenario;
    scenario.validate(graph.zoneNodeCount());
    if (request.episodes < 1)
        throw PatrolError(QStringLiteral("--episodes: at least one episode is needed, got %1").arg(request.episodes));
    if (request.starts.empty() && scenario.start != StartMode::Best)
        throw PatrolError(QStringLiteral("--init: the randomised planner mixes plans from one set of starts: use --init best or --starts with one set"));
    if (!request.starts.empty() && static_cast<int>(request.starts.size()) != scenario.agents)
        throw PatrolError(QStringLiteral("--starts: %1 start nodes, expected %2 (one per agent)").arg(request.starts.size()).arg(scenario.agents));
    for (int s : request.starts)
        if (s < 0 || s >= graph.nodeCount())
            throw PatrolError(QStringLiteral("--starts: node %1 is not a node id 0..%2").arg(s).arg(graph.nodeCount() - 1));

    RandomisedPlanReport report;
    report.request = request;
    report.starts = request.starts.empty() ? PatrolPlanner::episodeStarts(graph, scenario, 1, request.seed).front() : request.starts;
    const int n = scenario.agents, steps = scenario.steps;
    const RouteKind routes = PatrolPlanner::routeKind(config.convention);
    const bool withStarts = config.convention == PlanConvention::WithStarts;
    std::vector<int> topSizes;
    for (int psi : config.psi)
        topSizes.push_back(CoverageMetrics::topSize(graph.zoneNodeCount(), psi));

    // The deterministic plan and bound of every ψ: the bound sets the constraint, the plan is the baseline.
    QElapsedTimer clock;
    clock.start();
    for (size_t j = 0; j < config.psi.size(); ++j) {
        PlanRequest deterministic;
        deterministic.scenario = scenario;
        deterministic.plan.psi = config.psi[j];
        deterministic.plan.convention = config.convention;
        deterministic.plan.seed = request.seed;
        deterministic.starts = {report.starts};
        auto stage = feedback ? feedback->child(10.0 * j / config.psi.size(), 10.0 * (j + 1) / config.psi.size()) : nullptr;
        report.deterministic.push_back(PatrolPlanner::plan(graph, deterministic, stage.get()));
        report.boundW.push_back(report.deterministic.back().meanBoundW());
    }
    report.deterministicSeconds = clock.elapsed() / 1000.0;
    const size_t largest = static_cast<size_t>(std::max_element(config.psi.begin(), config.psi.end()) - config.psi.begin());
    const auto &deterministicRuns = report.deterministic[largest].evaluation.runs;
    report.deterministicPredictability = AuditMetrics::positionalPredictability(deterministicRuns, routes, graph.nodeCount());
    report.deterministicEntropyRate = AuditMetrics::entropyRate(deterministicRuns, routes, graph.nodeCount());

    // The pool: restarts of the search for the largest ψ, the least shared of each slot's kept.
    clock.restart();
    PlanConfig poolPlan;
    poolPlan.psi = *std::max_element(config.psi.begin(), config.psi.end());
    poolPlan.convention = config.convention;
    const PlanInstance instance(graph, report.starts, steps, poolPlan);
    const double b0 = PatrolPlanner::trivialBound(instance);
    // occupancy[(i·T + t)·M + v]: pool plans with patrol i on node v at step t + 1.
    std::vector<int> occupancy(static_cast<size_t>(n) * static_cast<size_t>(steps) * static_cast<size_t>(graph.nodeCount()), 0);
    const auto cell = [&](int i, int t, int v) {
        return (static_cast<size_t>(i) * static_cast<size_t>(steps) + static_cast<size_t>(t)) * static_cast<size_t>(graph.nodeCount()) + static_cast<size_t>(v);
    };
    std::set<std::vector<std::vector<int>>> seen;
    const int attempts = config.pool * 20; // slots that may come back as duplicates before the pool is declared exhausted
    for (int slot = 0; slot < attempts && static_cast<int>(report.pool.size()) < config.pool; ++slot) {
        if (canceled(feedback))
            throw PatrolError(QStringLiteral("plan: cancelled"));
        if (clock.elapsed() > config.poolSeconds * 1000.0) {
            report.poolTimeLimited = true;
            break;
        }
        std::vector<std::vector<int>> chosen;
        double chosenScore = -1e300;
        for (int c = 0; c < config.candidates; ++c) {
            const uint64_t searchSeed = splitMix64(splitMix64(request.seed ^ 0x52414e44ULL) + static_cast<uint64_t>(slot) * 1000003ULL + static_cast<uint64_t>(c));
            TeamOrienteeringSearch search(instance, searchSeed);
            search.setInsertNoise(config.insertNoise);
            QElapsedTimer searchClock;
            searchClock.start();
            const auto found = search.run(config.searchIterations, searchClock, config.poolSeconds, b0, nullptr);
            ++report.restarts;
            if (seen.count(found.walks))
                continue;
            double shared = 0.0;
            if (!report.pool.empty()) {
                for (int i = 0; i < n; ++i)
                    for (int t = 0; t < steps; ++t)
                        shared += occupancy[cell(i, t, found.walks[static_cast<size_t>(i)][static_cast<size_t>(t)])];
                shared /= static_cast<double>(report.pool.size()) * n * steps;
            }
            const double score = found.value - config.diversity * shared;
            if (score > chosenScore) {
                chosenScore = score;
                chosen = found.walks;
            }
        }
        if (chosen.empty())
            continue;
        for (int i = 0; i < n; ++i)
            for (int t = 0; t < steps; ++t)
                ++occupancy[cell(i, t, chosen[static_cast<size_t>(i)][static_cast<size_t>(t)])];
        seen.insert(chosen);
        report.pool.push_back(std::move(chosen));
        if (feedback)
            feedback->setProgress(10.0 + 80.0 * static_cast<double>(report.pool.size()) / config.pool);
    }

    // Every plan of the pool played by the environment, its W recounted from the replay.
    const std::vector<std::vector<int>> poolStarts(report.pool.size(), report.starts);
    const EvaluationResult poolReplay =
        PatrolPlanner::replayWalks(graph, scenario, routes, poolStarts, report.pool, QStringLiteral("randomised planner"), request.seed);
    for (size_t p = 0; p < report.pool.size(); ++p) {
        std::vector<double> w;
        const std::vector<int> recount = visitedOf(report.starts, report.pool[p], withStarts);
        for (size_t j = 0; j < topSizes.size(); ++j) {
            const int covered = CoverageMetrics::topCovered(graph, poolReplay.runs[p].visited, topSizes[j]).nodes;
            if (covered != CoverageMetrics::topCovered(graph, recount, topSizes[j]).nodes)
                throw PatrolError(QStringLiteral("randomised plan: pool plan %1: the replay covers %2 Top %3 nodes, the walks another number")
                                      .arg(p)
                                      .arg(covered)
                                      .arg(config.psi[j]));
            w.push_back(topSizes[j] > 0 ? static_cast<double>(covered) / topSizes[j] : 0.0);
        }
        report.poolW.push_back(std::move(w));
    }
    report.poolSeconds = clock.elapsed() / 1000.0;

    remix(graph, report, config.target);
    if (feedback)
        feedback->setProgress(100.0);
    return report;
}

void RandomisedPlanner::remix(const PatrolGraph &graph, RandomisedPlanReport &report, double target)
{
    RandomisedPlanRequest &request = report.request;
    request.config.target = target;
    request.config.validate();
    const RandomisedPlanConfig &config = request.config;
    const RouteKind routes = PatrolPlanner::routeKind(config.convention);

    // The distribution.
    QElapsedTimer clock;
    clock.start();
    std::vector<double> required;
    for (size_t j = 0; j < config.psi.size(); ++j)
        required.push_back(CoverageMetrics::topSize(graph.zoneNodeCount(), config.psi[j]) > 0 ? config.target * report.boundW[j] : 0.0);
    report.mixture = PlanMixture::solve(report.pool, report.poolW, required, config.objective, report.starts, config.mixtureIterations);
    report.mixtureSeconds = clock.elapsed() / 1000.0;

    // The episodes: draw, then play.
    report.draws.clear();
    std::vector<std::vector<std::vector<int>>> drawn;
    for (int k = 0; k < request.episodes; ++k) {
        report.draws.push_back(draw(request.seed, k, report.mixture.weights));
        drawn.push_back(report.pool[static_cast<size_t>(report.draws.back())]);
    }
    const std::vector<std::vector<int>> episodeStarts(drawn.size(), report.starts);
    report.evaluation = PatrolPlanner::replayWalks(graph, request.scenario, routes, episodeStarts, drawn, QStringLiteral("randomised planner"), request.seed);
    report.predictability = AuditMetrics::positionalPredictability(report.evaluation.runs, routes, graph.nodeCount());
    report.entropyRate = AuditMetrics::entropyRate(report.evaluation.runs, routes, graph.nodeCount());
}

std::vector<TradeOffPoint> RandomisedPlanner::tradeOff(const PatrolGraph &graph, const RandomisedPlanReport &report, const std::vector<double> &targets)
{
    const RandomisedPlanConfig &config = report.request.config;
    const RouteKind routes = PatrolPlanner::routeKind(config.convention);
    std::vector<TradeOffPoint> points;
    const size_t largest = static_cast<size_t>(std::max_element(config.psi.begin(), config.psi.end()) - config.psi.begin());
    points.push_back(TradeOffPoint::of(graph, report.deterministic[largest].evaluation.runs, report.request.scenario, routes, true,
                                       QStringLiteral("planner")));
    for (double target : targets) {
        RandomisedPlanReport mixed = report;
        remix(graph, mixed, target);
        TradeOffPoint point = TradeOffPoint::of(graph, mixed.evaluation.runs, report.request.scenario, routes, false, QStringLiteral("randomised planner"));
        point.target = target;
        points.push_back(std::move(point));
    }
    return points;
}

} // namespace patrol
