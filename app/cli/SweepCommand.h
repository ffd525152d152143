#pragma once

#include "CliCommand.h"

namespace patrol::cli {

// `patrol sweep plan|run|run-one|status|merge|emit-slurm`: multi-run experiments on this machine or
// a Slurm cluster (README "Running a sweep on a cluster"); the sweep folder model is core/sweep.
class SweepCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("sweep"); }
    QString summary() const override { return QStringLiteral("Plan, run (locally or on Slurm) and merge multi-seed sweeps"); }
    int run(const QStringList &arguments) override;
    static QString usage();

private:
    int plan(const QStringList &args);
    int runAll(const QStringList &args);
    int runOne(const QStringList &args);
    int status(const QStringList &args);
    int merge(const QStringList &args);
    int emitSlurm(const QStringList &args);
};

} // namespace patrol::cli
