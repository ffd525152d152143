#pragma once

#include <QStringList>

namespace patrol::cli {

// `patrol bench gemm`: what this machine's libtorch does on the matrix products that dominate the
// paper preset's update (model-spec §7.2 shapes: the QMIX hypernetworks on the 515-wide state,
// the GRU gates, the 256-wide layers), in GFLOP/s, forward and with the weight gradient; the
// ceiling beside `patrol bench train`'s measured rate (docs/benchmarks.md).
int runGemmBench(const QStringList &arguments);

} // namespace patrol::cli
