#include "PolicyChoice.h"

#include "PatrolError.h"
#include "env/GreedyPolicy.h"
#include "env/PatrolGraph.h"
#include "env/RandomPolicy.h"
#include "learn/LearnConfig.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QFile>
#include <QFileInfo>

namespace patrol {

PolicyChoice PolicyChoice::greedy(const ScenarioConfig &requested)
{
    PolicyChoice c;
    c.scenario = requested;
    c.scenario.lineOfSight = GreedyPolicy::kGreedyLineOfSight;
    c.policy = std::make_unique<GreedyPolicy>(GreedyPolicy::kGreedyLineOfSight);
    c.routes = RouteKind::StartAndPostStep;
    c.method = QStringLiteral("Greedy");
    c.losLabel = QStringLiteral("Greedy");
    return c;
}

PolicyChoice PolicyChoice::random(const ScenarioConfig &requested)
{
    PolicyChoice c;
    c.scenario = requested;
    c.policy = std::make_unique<RandomPolicy>();
    c.routes = RouteKind::PostStep;
    c.method = QStringLiteral("Random");
    c.losLabel = QString::number(requested.lineOfSight);
    return c;
}

PolicyChoice PolicyChoice::trained(const PolicySpec &spec, const ScenarioConfig &requested, const PatrolGraph &graph)
{
    QString checkpoint = spec.checkpoint;
    if (checkpoint.isEmpty()) {
        if (!QFileInfo(spec.runDir).isDir() || !QFile::exists(Trainer::checkpointPath(spec.runDir)))
            throw PatrolError(QStringLiteral("%1: not a trained run folder (no checkpoint.pt)").arg(spec.runDir));
        if (spec.which == RunCheckpoint::Best)
            checkpoint = Trainer::existingBestCheckpoint(spec.runDir);
    }
    auto loaded = TrainedPolicy::load(spec.runDir, checkpoint, requested, graph.observationSize(requested), spec.argmax);
    PolicyChoice c;
    c.scenario = requested;
    c.routes = RouteKind::PostStep;
    c.method = toString(loaded->checkpointState().learn.algorithm).toUpper();
    if (spec.checkpoint.isEmpty() && spec.which == RunCheckpoint::Best)
        c.method += QStringLiteral(" (best)");
    c.losLabel = QString::number(requested.lineOfSight);
    c.policy = std::move(loaded);
    return c;
}

PolicyChoice PolicyChoice::resolve(const PolicySpec &spec, const ScenarioConfig &requested, const PatrolGraph &graph)
{
    switch (spec.kind) {
    case PolicySpec::Kind::Greedy:
        return greedy(requested);
    case PolicySpec::Kind::Random:
        return random(requested);
    case PolicySpec::Kind::Trained:
        break;
    }
    return trained(spec, requested, graph);
}

int PolicyChoice::episodesFor(int requested) const
{
    return policy->isDeterministic() && scenario.start == StartMode::Best ? 1 : requested;
}

EvaluationRequest PolicyChoice::evaluationRequest(uint64_t seed, int episodes) const
{
    EvaluationRequest request;
    request.scenario = scenario;
    request.routes = routes;
    request.seed = seed;
    request.episodes = episodesFor(episodes);
    return request;
}

} // namespace patrol
