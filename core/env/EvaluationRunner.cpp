#include "EvaluationRunner.h"

#include "BatchedPatrolEnv.h"
#include "Feedback.h"
#include "JsonFields.h"
#include "PatrolError.h"
#include "PatrolGraph.h"
#include "PatrolPolicy.h"

#include <QJsonArray>

#include <algorithm>

namespace patrol {

QString routeKindName(RouteKind kind)
{
    return kind == RouteKind::PostStep ? QStringLiteral("post_step") : QStringLiteral("start_and_post_step");
}

QJsonObject EvaluationRequest::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("scenario"), scenario.toJson());
    o.insert(QStringLiteral("episodes"), episodeCount());
    o.insert(QStringLiteral("seed"), QString::number(seed));
    if (firstEpisode != 0)
        o.insert(QStringLiteral("first_episode"), QString::number(firstEpisode));
    o.insert(QStringLiteral("routes"), routeKindName(routes));
    o.insert(QStringLiteral("given_starts"), !starts.empty());
    o.insert(QStringLiteral("entropy_episodes"), entropyEpisodes);
    return o;
}

QJsonObject EpisodeRun::toJson() const
{
    QJsonArray r;
    for (const auto &route : routes)
        r.append(toJsonArray(route));
    QJsonObject o;
    o.insert(QStringLiteral("episode"), static_cast<qint64>(episode));
    o.insert(QStringLiteral("starts"), toJsonArray(starts));
    o.insert(QStringLiteral("routes"), r);
    o.insert(QStringLiteral("visited"), toJsonArray(visited));
    return o;
}

namespace {

QJsonObject settings(const EvaluationResult &r)
{
    QJsonObject o;
    o.insert(QStringLiteral("policy"), r.policy);
    o.insert(QStringLiteral("scenario"), r.scenario.toJson());
    o.insert(QStringLiteral("routes"), routeKindName(r.routes));
    o.insert(QStringLiteral("seed"), QString::number(r.seed));
    o.insert(QStringLiteral("deterministic_single_run"), r.deterministicSingleRun);
    return o;
}

} // namespace

QJsonObject EvaluationResult::toJson() const
{
    QJsonObject o = settings(*this);
    const QJsonObject metrics = coverage.toJson();
    for (auto it = metrics.begin(); it != metrics.end(); ++it)
        o.insert(it.key(), it.value());
    return o;
}

QJsonObject EvaluationResult::runsJson() const
{
    QJsonObject o = settings(*this);
    QJsonArray episodes;
    for (const EpisodeRun &run : runs)
        episodes.append(run.toJson());
    o.insert(QStringLiteral("episodes"), episodes);
    return o;
}

EvaluationResult EvaluationRunner::run(const PatrolGraph &graph, const EvaluationRequest &request, PatrolPolicy &policy, Feedback *feedback)
{
    const ScenarioConfig &config = request.scenario;
    const int n = config.agents;
    const int total = request.episodeCount();
    if (total < 1)
        throw PatrolError(QStringLiteral("--episodes: at least one episode is needed, got %1").arg(total));
    for (size_t k = 0; k < request.starts.size(); ++k) {
        if (static_cast<int>(request.starts[k].size()) != n)
            throw PatrolError(QStringLiteral("--starts: episode %1 lists %2 start nodes, expected %3 (one per agent)")
                                  .arg(k)
                                  .arg(request.starts[k].size())
                                  .arg(n));
    }
    const int batch = std::max(1, std::min(request.batch, total));
    BatchedPatrolEnv env(graph, config, batch, request.seed);
    const int d = env.observationSize();
    const int m = graph.nodeCount();
    std::vector<float> obs(static_cast<size_t>(batch) * n * d), masks(static_cast<size_t>(batch) * n * 9);
    std::vector<int32_t> actions(static_cast<size_t>(batch) * n), starts(static_cast<size_t>(batch) * n);
    const EnvBuffers out{obs.data(), masks.data(), nullptr};
    const bool withStart = request.routes == RouteKind::StartAndPostStep;
    const int routeLength = config.steps + (withStart ? 1 : 0);

    EvaluationResult result;
    result.policy = policy.name();
    result.scenario = config;
    result.routes = request.routes;
    result.seed = request.seed;
    result.deterministicSingleRun = policy.isDeterministic() && total == 1;
    result.runs.resize(static_cast<size_t>(total));

    for (int first = 0; first < total; first += batch) {
        if (canceled(feedback))
            throw PatrolError(QStringLiteral("evaluation: canceled"));
        const int active = std::min(batch, total - first);
        if (!request.starts.empty()) {
            for (int e = 0; e < batch; ++e) {
                const auto &s = request.starts[static_cast<size_t>(std::min(first + e, total - 1))];
                std::copy(s.begin(), s.end(), starts.begin() + static_cast<ptrdiff_t>(e) * n);
            }
            env.resetWithStarts(request.firstEpisode + first, starts.data(), out);
        } else {
            env.reset(request.firstEpisode + first, out);
        }
        policy.beginEpisodes(batch * n);
        for (int e = 0; e < active; ++e) {
            EpisodeRun &run = result.runs[static_cast<size_t>(first + e)];
            run.episode = request.firstEpisode + first + e;
            run.starts.assign(env.positions() + static_cast<size_t>(e) * n, env.positions() + static_cast<size_t>(e + 1) * n);
            run.routes.assign(static_cast<size_t>(n), {});
            for (int i = 0; i < n; ++i) {
                run.routes[i].reserve(static_cast<size_t>(routeLength));
                if (withStart)
                    run.routes[i].push_back(run.starts[i]);
            }
        }
        const PolicyInput input = PolicyInput::fromEnv(env, obs.data(), masks.data());
        while (!env.done()) {
            policy.act(input, actions.data());
            env.step(actions.data(), out);
            for (int e = 0; e < active; ++e) {
                EpisodeRun &run = result.runs[static_cast<size_t>(first + e)];
                for (int i = 0; i < n; ++i)
                    run.routes[i].push_back(env.positions()[static_cast<size_t>(e) * n + i]);
            }
        }
        for (int e = 0; e < active; ++e) {
            EpisodeRun &run = result.runs[static_cast<size_t>(first + e)];
            run.counts.assign(static_cast<size_t>(m), 0);
            if (withStart) {
                const int32_t *vis = env.visits(e);
                run.counts.assign(vis, vis + m);
            } else {
                for (const auto &route : run.routes)
                    for (int v : route)
                        ++run.counts[static_cast<size_t>(v)];
            }
            for (int v = 0; v < m; ++v)
                if (run.counts[static_cast<size_t>(v)] > 0)
                    run.visited.push_back(v);
        }
        if (feedback)
            feedback->setProgress(100.0 * (first + active) / total);
    }
    result.coverage = CoverageMetrics::compute(graph, result.runs, n, config.steps, result.deterministicSingleRun, request.entropyEpisodes);
    return result;
}

} // namespace patrol
