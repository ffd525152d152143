#pragma once

#include "CliCommand.h"
#include "EvaluateCommand.h"

#include <vector>

namespace patrol::cli {

// `patrol study`: coverage against the number of patrols N (greedy, and trained runs at their own
// N), with the knee of each curve: the paper's question of how many patrols a zone needs.
class StudyCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("study"); }
    QString summary() const override { return QStringLiteral("Patrol-count study: coverage W3..W20 against N = 1..10, with the knee"); }
    int run(const QStringList &arguments) override;

    static QString usage();
};

} // namespace patrol::cli
