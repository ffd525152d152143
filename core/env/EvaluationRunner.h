#pragma once

#include "CoverageMetrics.h"
#include "ScenarioConfig.h"

#include <QJsonObject>
#include <QString>

#include <cstdint>
#include <vector>

namespace patrol {

class Feedback;
class PatrolGraph;
class PatrolPolicy;

// How routes and visited sets are recorded (model-spec §6.1).
enum class RouteKind {
    PostStep,         // MARL: the 50 post-step nodes; visited = distinct route nodes
    StartAndPostStep, // greedy: the start node + 50 post-step nodes; visited = nodes with vis > 0
};
QString routeKindName(RouteKind kind); // "post_step", "start_and_post_step"

struct EvaluationRequest
{
    ScenarioConfig scenario;
    int episodes = 100;    // S (ignored when starts is given: S = starts.size())
    uint64_t seed = 1;     // episode k's generator is seeded with episodeSeed(seed, k) (EpisodeSeed.h)
    int64_t firstEpisode = 0; // the recorded episodes are k = firstEpisode .. firstEpisode + S − 1 of the seed
    int batch = 100;       // episodes stepped together; results do not depend on it
    RouteKind routes = RouteKind::PostStep;
    std::vector<std::vector<int>> starts; // optional: start nodes per episode, N each
    int entropyEpisodes = 100;            // the reference's hard-coded divisor of §6.3

    int episodeCount() const { return starts.empty() ? episodes : static_cast<int>(starts.size()); }
    QJsonObject toJson() const;
};

// One recorded episode.
struct EpisodeRun
{
    int64_t episode = 0;
    std::vector<int> starts;               // [N]
    std::vector<std::vector<int>> routes;  // [N][T] (post-step) or [N][T+1] (start first)
    std::vector<int> visited;              // ascending node ids
    std::vector<int32_t> counts;           // [M] per node: vis (greedy kind) or route occurrences (MARL kind)

    QJsonObject toJson() const;            // episode, starts, routes, visited
};

struct EvaluationResult
{
    QString policy;
    ScenarioConfig scenario;
    RouteKind routes = RouteKind::PostStep;
    uint64_t seed = 1;
    bool deterministicSingleRun = false;
    CoverageResult coverage;
    std::vector<EpisodeRun> runs;

    QJsonObject toJson() const;     // settings + coverage metrics
    QJsonObject runsJson() const;   // settings + every episode's starts and routes
};

// Runs S episodes of a policy and computes the coverage metrics (model-spec §6).
class EvaluationRunner
{
public:
    // Throws PatrolError for a bad scenario or bad starts; "canceled" when feedback is canceled.
    static EvaluationResult run(const PatrolGraph &graph, const EvaluationRequest &request, PatrolPolicy &policy,
                                Feedback *feedback = nullptr);
};

} // namespace patrol
