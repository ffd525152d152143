#include "BenchCommand.h"
#include "EnvBench.h"
#include "GemmBench.h"
#include "GridBench.h"
#include "PlanBench.h"
#include "TrainBench.h"
#include "MapBench.h"

#include <QTextStream>

#include <cstdio>

namespace patrol::cli {

std::vector<BenchmarkEntry> benchmarkEntries()
{
    return {
        gridBenchmark(),
        studio::mapBenchmark(),
        {QStringLiteral("env"), QStringLiteral("Environment agent-steps/s and greedy evaluation time"), runEnvBench},
        {QStringLiteral("train"), QStringLiteral("Training env-steps/s of a preset (a few iterations after warm-up)"), runTrainBench},
        {QStringLiteral("plan"), QStringLiteral("Planner time, bound and gap per psi (search, bound B0/B1, replay)"), runPlanBench},
        {QStringLiteral("gemm"), QStringLiteral("GFLOP/s of the matrix products of the paper preset's update"), runGemmBench},
    };
}

int BenchCommand::run(const QStringList &arguments)
{
    QTextStream out(stdout);
    QTextStream err(stderr);
    const auto entries = benchmarkEntries();
    const auto usage = [&](QTextStream &s) {
        s << "Usage: patrol bench <name> [options]\n\nBenchmarks:\n";
        for (const auto &e : entries)
            s << "  " << e.name.leftJustified(10) << e.summary << "\n";
        s << "\nRun `patrol bench <name> --help` for its options.\n";
    };
    if (arguments.isEmpty() || arguments.first() == QLatin1String("--help") || arguments.first() == QLatin1String("-h")) {
        usage(arguments.isEmpty() ? err : out);
        return arguments.isEmpty() ? 2 : 0;
    }
    for (const auto &e : entries) {
        if (e.name == arguments.first())
            return e.run(arguments.mid(1));
    }
    err << "patrol bench: unknown benchmark \"" << arguments.first() << "\"\n";
    usage(err);
    return 2;
}

} // namespace patrol::cli
