#include "RandomisedPlanner.h"

#include "Feedback.h"
#include "JsonFields.h"
#include "PatrolError.h"
#include "PlanInstance.h"
#include "TeamOrienteeringSearch.h"
#include "WalkDiversifier.h"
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
    o.insert(QStringLiteral("wander"), wander);
    o.insert(QStringLiteral("search_iterations"), searchIterations);
    o.insert(QStringLiteral("mixture_iterations"), mixtureIterations);
    o.insert(QStringLiteral("pool_seconds"), poolSeconds);
    return o;
}

QJsonObject RandomisedStartSet::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("starts"), toJsonArray(starts));
    o.insert(QStringLiteral("pool_size"), static_cast<int>(pool.size()));
    o.insert(QStringLiteral("restarts"), restarts);
    o.insert(QStringLiteral("time_limited"), timeLimited);
    o.insert(QStringLiteral("bound_W"), toJsonArray(boundW));
    QJsonArray w;
    for (const auto &row : poolW)
        w.append(toJsonArray(row));
    o.insert(QStringLiteral("pool_W"), w);
    o.insert(QStringLiteral("mixture"), mixture.toJson());
    return o;
}

int RandomisedPlanReport::poolSize() const
{
    int total = 0;
    for (const RandomisedStartSet &set : sets)
        total += static_cast<int>(set.pool.size());
    return total;
}

int RandomisedPlanReport::restarts() const
{
    int total = 0;
    for (const RandomisedStartSet &set : sets)
        total += set.restarts;
    return total;
}

bool RandomisedPlanReport::poolTimeLimited() const
{
    return std::any_of(sets.begin(), sets.end(), [](const RandomisedStartSet &set) { return set.timeLimited; });
}

bool RandomisedPlanReport::constraintMet() const
{
    return std::all_of(sets.begin(), sets.end(), [](const RandomisedStartSet &set) { return set.mixture.constraintMet; });
}

std::vector<double> RandomisedPlanReport::expectedCoverage() const
{
    std::vector<double> mean(request.config.psi.size(), 0.0);
    for (const RandomisedStartSet &set : sets)
        for (size_t j = 0; j < mean.size() && j < set.mixture.coverage.size(); ++j)
            mean[j] += set.mixture.coverage[j] / static_cast<double>(sets.size());
    return mean;
}

std::vector<double> RandomisedPlanReport::requiredCoverage() const
{
    std::vector<double> mean(request.config.psi.size(), 0.0);
    for (const RandomisedStartSet &set : sets)
        for (size_t j = 0; j < mean.size() && j < set.mixture.required.size(); ++j)
            mean[j] += set.mixture.required[j] / static_cast<double>(sets.size());
    return mean;
}

QJsonObject RandomisedPlanReport::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("config"), request.config.toJson());
    o.insert(QStringLiteral("init"), request.starts.empty() ? startModeName(request.scenario.start) : QStringLiteral("given"));
    o.insert(QStringLiteral("seed"), QString::number(request.seed));
    o.insert(QStringLiteral("episodes"), static_cast<int>(draws.size()));
    o.insert(QStringLiteral("pool_size"), poolSize());
    o.insert(QStringLiteral("restarts"), restarts());
    o.insert(QStringLiteral("pool_time_limited"), poolTimeLimited());
    o.insert(QStringLiteral("pool_seconds"), poolSeconds);
    o.insert(QStringLiteral("mixture_seconds"), mixtureSeconds);
    o.insert(QStringLiteral("deterministic_seconds"), deterministicSeconds);
    QJsonArray detW;
    for (const PlanReport &r : deterministic)
        detW.append(r.meanW());
    o.insert(QStringLiteral("bound_W"), toJsonArray(boundW));
    o.insert(QStringLiteral("deterministic_W"), detW);
    o.insert(QStringLiteral("constraint_met"), constraintMet());
    o.insert(QStringLiteral("expected_W"), toJsonArray(expectedCoverage()));
    o.insert(QStringLiteral("required_W"), toJsonArray(requiredCoverage()));
    QJsonArray setsJson;
    for (const RandomisedStartSet &set : sets)
        setsJson.append(set.toJson());
    o.insert(QStringLiteral("start_sets"), setsJson);
    o.insert(QStringLiteral("draws"), toJsonArray(draws));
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

namespace {

// The pool of one set of starts: restarts of the search for the largest ψ, of each slot's
// candidates the one sharing least with the pool so far. Set 0's searches are seeded as they were
// before there were several sets, so a best-start pool does not depend on the start mode code.
void buildPool(const PatrolGraph &graph, const RandomisedPlanRequest &request, const WalkDiversifier &diversifier, size_t setIndex, int poolSize,
               double seconds, RandomisedStartSet &set, Feedback *feedback, double progressFrom, double progressTo)
{
    const RandomisedPlanConfig &config = request.config;
    const int n = request.scenario.agents, steps = request.scenario.steps;
    PlanConfig poolPlan;
    poolPlan.psi = *std::max_element(config.psi.begin(), config.psi.end());
    poolPlan.convention = config.convention;
    const PlanInstance instance(graph, set.starts, steps, poolPlan);
    const double b0 = PatrolPlanner::trivialBound(instance);
    // occupancy[(i·T + t)·M + v]: pool plans with patrol i on node v at step t + 1.
    std::vector<int> occupancy(static_cast<size_t>(n) * static_cast<size_t>(steps) * static_cast<size_t>(graph.nodeCount()), 0);
    const auto cell = [&](int i, int t, int v) {
        return (static_cast<size_t>(i) * static_cast<size_t>(steps) + static_cast<size_t>(t)) * static_cast<size_t>(graph.nodeCount()) + static_cast<size_t>(v);
    };
    const uint64_t setSeed = RandomisedPlanner::splitMix64(request.seed ^ 0x52414e44ULL) + static_cast<uint64_t>(setIndex) * 0x9e3779b97f4a7c15ULL;
    QElapsedTimer clock;
    clock.start();
    std::set<std::vector<std::vector<int>>> seen;
    const int attempts = poolSize * 20; // slots that may come back as duplicates before the pool is declared exhausted
    for (int slot = 0; slot < attempts && static_cast<int>(set.pool.size()) < poolSize; ++slot) {
        if (canceled(feedback))
            throw PatrolError(QStringLiteral("plan: cancelled"));
        // The first plan of a set is always searched, so no set is left without one.
        if (!set.pool.empty() && clock.elapsed() > seconds * 1000.0) {
            set.timeLimited = true;
            break;
        }
        std::vector<std::vector<int>> chosen;
        double chosenScore = -1e300;
        for (int c = 0; c < config.candidates; ++c) {
            const uint64_t searchSeed = RandomisedPlanner::splitMix64(setSeed + static_cast<uint64_t>(slot) * 1000003ULL + static_cast<uint64_t>(c));
            TeamOrienteeringSearch search(instance, searchSeed);
            search.setInsertNoise(config.insertNoise);
            QElapsedTimer searchClock;
            searchClock.start();
            auto found = search.run(config.searchIterations, searchClock, config.poolSeconds, b0, nullptr);
            ++set.restarts;
            if (config.wander) {
                std::mt19937_64 rng(searchSeed ^ 0x57414e444552ULL);
                found.walks = diversifier.diversify(set.starts, found.walks, rng);
                found.value = instance.coverage(found.walks);
            }
            if (seen.count(found.walks))
                continue;
            double shared = 0.0;
            if (!set.pool.empty()) {
                for (int i = 0; i < n; ++i)
                    for (int t = 0; t < steps; ++t)
                        shared += occupancy[cell(i, t, found.walks[static_cast<size_t>(i)][static_cast<size_t>(t)])];
                shared /= static_cast<double>(set.pool.size()) * n * steps;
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
        set.pool.push_back(std::move(chosen));
        if (feedback)
            feedback->setProgress(progressFrom + (progressTo - progressFrom) * static_cast<double>(set.pool.size()) / poolSize);
    }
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
    if (!request.starts.empty() && static_cast<int>(request.starts.size()) != scenario.agents)
        throw PatrolError(QStringLiteral("--starts: %1 start nodes, expected %2 (one per agent)").arg(request.starts.size()).arg(scenario.agents));
    for (int s : request.starts)
        if (s < 0 || s >= graph.nodeCount())
            throw PatrolError(QStringLiteral("--starts: node %1 is not a node id 0..%2").arg(s).arg(graph.nodeCount() - 1));

    RandomisedPlanReport report;
    report.request = request;
    // The sets of starts: the given one, the best start's one, or each episode's own.
    std::vector<std::vector<int>> setStarts;
    if (!request.starts.empty())
        setStarts = {request.starts};
    else if (scenario.start == StartMode::Best)
        setStarts = PatrolPlanner::episodeStarts(graph, scenario, 1, request.seed);
    else
        setStarts = PatrolPlanner::episodeStarts(graph, scenario, request.episodes, request.seed);
    report.sets.resize(setStarts.size());
    for (size_t s = 0; s < setStarts.size(); ++s)
        report.sets[s].starts = setStarts[s];
    const RouteKind routes = PatrolPlanner::routeKind(config.convention);
    const bool withStarts = config.convention == PlanConvention::WithStarts;
    std::vector<int> topSizes;
    for (int psi : config.psi)
        topSizes.push_back(CoverageMetrics::topSize(graph.zoneNodeCount(), psi));

    // The deterministic plan and bound of every ψ and set: the bound sets the constraint, the plan is the baseline.
    QElapsedTimer clock;
    clock.start();
    for (size_t j = 0; j < config.psi.size(); ++j) {
        PlanRequest deterministic;
        deterministic.scenario = scenario;
        deterministic.plan.psi = config.psi[j];
        deterministic.plan.convention = config.convention;
        deterministic.plan.seed = request.seed;
        deterministic.starts = setStarts;
        auto stage = feedback ? feedback->child(10.0 * j / config.psi.size(), 10.0 * (j + 1) / config.psi.size()) : nullptr;
        report.deterministic.push_back(PatrolPlanner::plan(graph, deterministic, stage.get()));
        const PlanReport &planned = report.deterministic.back();
        report.boundW.push_back(planned.meanBoundW());
        for (size_t s = 0; s < report.sets.size(); ++s)
            report.sets[s].boundW.push_back(planned.plans[s].boundW(planned.topEst));
    }
    report.deterministicSeconds = clock.elapsed() / 1000.0;
    const size_t largest = static_cast<size_t>(std::max_element(config.psi.begin(), config.psi.end()) - config.psi.begin());
    const auto &deterministicRuns = report.deterministic[largest].evaluation.runs;
    report.deterministicPredictability = AuditMetrics::positionalPredictability(deterministicRuns, routes, graph.nodeCount());
    report.deterministicEntropyRate = AuditMetrics::entropyRate(deterministicRuns, routes, graph.nodeCount());

    // The pools: `pool` plans and the time cap shared out among the sets.
    clock.restart();
    const int largestPsi = *std::max_element(config.psi.begin(), config.psi.end());
    const auto &ranked = graph.zoneNodesByEstDescending();
    const std::vector<int> prizeNodes(ranked.begin(), ranked.begin() + CoverageMetrics::topSize(graph.zoneNodeCount(), largestPsi));
    const WalkDiversifier diversifier(graph, prizeNodes, scenario.steps);
    const int sets = static_cast<int>(report.sets.size());
    const int perSet = std::max(1, (config.pool + sets - 1) / sets);
    for (int s = 0; s < sets; ++s) {
        RandomisedStartSet &set = report.sets[static_cast<size_t>(s)];
        buildPool(graph, request, diversifier, static_cast<size_t>(s), perSet, config.poolSeconds / sets, set, feedback, 10.0 + 80.0 * s / sets,
                  10.0 + 80.0 * (s + 1) / sets);

        // Every plan played by the environment, its W recounted from the replay.
        const std::vector<std::vector<int>> poolStarts(set.pool.size(), set.starts);
        const EvaluationResult poolReplay =
            PatrolPlanner::replayWalks(graph, scenario, routes, poolStarts, set.pool, QStringLiteral("randomised planner"), request.seed);
        for (size_t p = 0; p < set.pool.size(); ++p) {
            std::vector<double> w;
            const std::vector<int> recount = visitedOf(set.starts, set.pool[p], withStarts);
            for (size_t j = 0; j < topSizes.size(); ++j) {
                const int covered = CoverageMetrics::topCovered(graph, poolReplay.runs[p].visited, topSizes[j]).nodes;
                if (covered != CoverageMetrics::topCovered(graph, recount, topSizes[j]).nodes)
                    throw PatrolError(QStringLiteral("randomised plan: pool plan %1: the replay covers %2 Top %3 nodes, the walks another number")
                                          .arg(p)
                                          .arg(covered)
                                          .arg(config.psi[j]));
                w.push_back(topSizes[j] > 0 ? static_cast<double>(covered) / topSizes[j] : 0.0);
            }
            set.poolW.push_back(std::move(w));
        }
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

    // The distribution of every set.
    QElapsedTimer clock;
    clock.start();
    for (RandomisedStartSet &set : report.sets) {
        std::vector<double> required;
        for (size_t j = 0; j < config.psi.size(); ++j)
            required.push_back(CoverageMetrics::topSize(graph.zoneNodeCount(), config.psi[j]) > 0 ? config.target * set.boundW[j] : 0.0);
        set.mixture = PlanMixture::solve(set.pool, set.poolW, required, config.objective, set.starts, config.mixtureIterations);
    }
    report.mixtureSeconds = clock.elapsed() / 1000.0;

    // The episodes: draw from the episode's set, then play.
    report.draws.clear();
    std::vector<std::vector<std::vector<int>>> drawn;
    std::vector<std::vector<int>> episodeStarts;
    for (int k = 0; k < request.episodes; ++k) {
        const RandomisedStartSet &set = report.setOf(k);
        report.draws.push_back(draw(request.seed, k, set.mixture.weights));
        drawn.push_back(set.pool[static_cast<size_t>(report.draws.back())]);
        episodeStarts.push_back(set.starts);
    }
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
    points.push_back(TradeOffPoint::of(graph, report.deterministic[largest].evaluation.runs, report.request.scenario, routes,
                                       report.sets.size() == 1, QStringLiteral("planner")));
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
