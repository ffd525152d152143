#pragma once

#include "BenchCommand.h"

namespace patrol::cli {

// `patrol bench grid`: times the Mesa build and a synthetic ~20,000-segment, 150 km² city.
BenchmarkEntry gridBenchmark();

} // namespace patrol::cli
