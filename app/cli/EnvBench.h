#pragma once

#include <QStringList>

namespace patrol::cli {

// `patrol bench env`: agent-steps per second of BatchedPatrolEnv on one thread (observations,
// masks and rewards written), plus the time of 100 greedy evaluation episodes with N = 10.
// --json writes {"agent_steps_per_s": …, settings}.
int runEnvBench(const QStringList &arguments);

} // namespace patrol::cli
