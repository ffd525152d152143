#include "TrainedRunLoader.h"

#include "PatrolError.h"
#include "env/PatrolGraph.h"
#include "learn/LearnConfig.h"
#include "learn/TrainedPolicy.h"
#include "learn/Trainer.h"

#include <QFile>
#include <QFileInfo>

namespace patrol::studio {

TrainedRun loadTrainedRun(const QString &runDir, const ScenarioConfig &scenario, const PatrolGraph &graph, RunCheckpoint which)
{
    if (!QFileInfo(runDir).isDir() || !QFile::exists(Trainer::checkpointPath(runDir)))
        throw PatrolError(QStringLiteral("%1: not a trained run folder (no checkpoint.pt)").arg(runDir));
    const QString checkpoint = which == RunCheckpoint::Best ? Trainer::existingBestCheckpoint(runDir) : QString();
    auto trained = TrainedPolicy::load(runDir, checkpoint, scenario, graph.observationSize(scenario), false);
    TrainedRun run;
    run.method = toString(trained->checkpointState().learn.algorithm).toUpper();
    run.policy = std::move(trained);
    return run;
}

} // namespace patrol::studio
