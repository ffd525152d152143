#include "PolicyEvaluation.h"

#include "env/EvaluationRunner.h"
#include "eval/PolicyChoice.h"
#include "env/PatrolGraph.h"
#include "env/PatrolPolicy.h"

namespace patrol {

uint64_t evaluationSeed(uint64_t trainingSeed)
{
    return trainingSeed * 1000003ULL + 0x9e3779b97f4aULL;
}

EvaluationMetrics evaluatePolicy(const PatrolGraph &graph, const ScenarioConfig &scenario, PatrolPolicy &policy,
                                 int episodes, uint64_t seed, bool includeStart)
{
    EvaluationRequest request;
    request.scenario = scenario;
    request.episodes = episodes;
    request.seed = seed;
    request.batch = episodes;
    request.entropyEpisodes = episodes; // = the reference's 100 for 100 episodes
    request.routes = includeStart ? RouteKind::StartAndPostStep : RouteKind::PostStep;
    const EvaluationResult r = EvaluationRunner::run(graph, request, policy);
    EvaluationMetrics m;
    m.episodes = r.coverage.episodes;
    auto w = [&](int psi) {
        const PsiCoverage *c = r.coverage.find(psi);
        return c && c->w ? *c->w : 0.0;
    };
    m.w3 = w(3);
    m.w5 = w(5);
    m.w10 = w(10);
    m.w20 = w(20);
    m.entropy = r.coverage.entropyPaper;
    return m;
}

EvaluationMetrics evaluateGreedyBaseline(const PatrolGraph &graph, const ScenarioConfig &scenario, int episodes, uint64_t seed)
{
    const PolicyChoice greedy = PolicyChoice::greedy(scenario);
    return evaluatePolicy(graph, greedy.scenario, *greedy.policy, greedy.episodesFor(episodes), evaluationSeed(seed),
                          greedy.routes == RouteKind::StartAndPostStep);
}

} // namespace patrol
