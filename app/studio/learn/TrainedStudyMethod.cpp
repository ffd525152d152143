#include "TrainedStudyMethod.h"

#include "env/PatrolGraph.h"
#include "learn/RunSummary.h"
#include "learn/TrainedPolicy.h"

namespace patrol::studio {

StudyMethod trainedStudyMethod(const RunSummary &run)
{
    StudyMethod m;
    m.name = QStringLiteral("%1 L=%2 N=%3 (%4)").arg(run.algorithmName()).arg(run.scenario.lineOfSight).arg(run.scenario.agents).arg(run.name);
    m.losLabel = QString::number(run.scenario.lineOfSight);
    const ScenarioConfig trained = run.scenario;
    const QString runDir = run.runDir;
    m.make = [trained, runDir](const ScenarioConfig &scenario, const PatrolGraph &graph) -> std::optional<StudyPolicy> {
        if (scenario.agents != trained.agents)
            return std::nullopt;
        StudyPolicy p;
        p.scenario = trained;
        p.scenario.start = scenario.start;
        p.policy = TrainedPolicy::load(runDir, QString(), p.scenario, graph.observationSize(p.scenario), false);
        p.routes = RouteKind::PostStep;
        return p;
    };
    return m;
}

} // namespace patrol::studio
