#pragma once

#include "env/ScenarioConfig.h"

#include <QString>

#include <memory>

namespace patrol {
class PatrolGraph;
class PatrolPolicy;
}

namespace patrol::studio {

// A trained policy for the Evaluation dock, and the name of its algorithm ("VDPPO", ...).
struct TrainedRun
{
    std::unique_ptr<PatrolPolicy> policy;
    QString method;
};

// Which checkpoint of a run: checkpoint.pt (the latest, as `patrol evaluate --policy RUN_DIR`) or
// best.pt (the best periodic evaluation, as `--best`).
enum class RunCheckpoint { Latest, Best };

// Loads RUN_DIR/checkpoint.pt (or best.pt) for the scenario (checked against the checkpoint's N, L, D, T;
// sampling, not argmax, as patrol evaluate). Throws PatrolError naming the folder.
// Kept out of app/studio/*.cpp on purpose: it pulls in libtorch's headers, which lupdate would
// otherwise parse for every translation update.
TrainedRun loadTrainedRun(const QString &runDir, const ScenarioConfig &scenario, const PatrolGraph &graph,
                          RunCheckpoint which = RunCheckpoint::Latest);

} // namespace patrol::studio
