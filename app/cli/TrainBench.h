#pragma once

#include <QStringList>

namespace patrol::cli {

// `patrol bench train`: a short training (one warm-up iteration, then timed ones) on the Mesa
// table; prints env-steps/s and writes {"env_steps_per_s": …, settings} with --json.
int runTrainBench(const QStringList &arguments);

} // namespace patrol::cli
