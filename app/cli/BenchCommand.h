#pragma once

#include "CliCommand.h"

namespace patrol::cli {

// `patrol bench <name> [options]`: speed and memory benchmarks (figures go to docs/benchmarks.md).
struct BenchmarkEntry
{
    QString name;
    QString summary;
    std::function<int(const QStringList &arguments)> run;
};

// The registered benchmarks; each lives in its own file (GridBench.cpp, EnvBench.cpp, ...).
std::vector<BenchmarkEntry> benchmarkEntries();

class BenchCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("bench"); }
    QString summary() const override { return QStringLiteral("Benchmarks: grid building, environment stepping, training"); }
    int run(const QStringList &arguments) override;
};

} // namespace patrol::cli
