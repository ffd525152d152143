#pragma once

#include "CliCommand.h"

#include "EvaluateCommand.h"
#include "learn/Trainer.h"

namespace patrol::cli {

// `patrol train`: headless training of VDPPO / IPPO / MAPPO into a run folder (docs/training.md).
class TrainCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("train"); }
    QString summary() const override { return QStringLiteral("Train a patrol policy (VDPPO, IPPO, MAPPO) into a run folder"); }
    int run(const QStringList &arguments) override;

    // Parses the shared training flags (also used by `patrol bench train`); throws PatrolError
    // naming the flag. `requireOut` = false lets the bench run without --out.
    static TrainerSettings parseSettings(const QStringList &arguments, bool requireOut);
    static QString usage();
};

} // namespace patrol::cli
