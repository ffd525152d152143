#pragma once

#include <QStringList>

namespace patrol::cli {

// `patrol bench plan`: the wall-clock time of PatrolPlanner on a cell table for each ψ (search,
// bound and the environment's replay), with the value, bound, gap and load average reached.
// --json writes the figures with the settings.
int runPlanBench(const QStringList &arguments);

} // namespace patrol::cli
