#pragma once

#include "BenchCommand.h"

namespace patrol::studio {

// `patrol bench map`: frame times of the map renderer on a synthetic ~60,000-cell city.
cli::BenchmarkEntry mapBenchmark();

} // namespace patrol::studio
