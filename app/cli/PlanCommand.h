#pragma once

#include "CliCommand.h"

#include "plan/PatrolPlanner.h"
#include "plan/RandomisedPlanner.h"

#include <vector>

namespace patrol::cli {

// `patrol plan`: near-optimal deterministic walks for each ψ, the upper bound no policy can beat
// from the same starts, the gap, and the paper-layout rows "Plan" and "Bound".
class PlanCommand : public CliCommand
{
public:
    QString name() const override { return QStringLiteral("plan"); }
    QString summary() const override { return QStringLiteral("Plan the best routes a zone allows, with an upper bound on W3..W20"); }
    int run(const QStringList &arguments) override;

    static QString usage();
    // "3" or "3,5,10,20": percentages 1..100, each once. Throws PatrolError naming --psi.
    static std::vector<int> parsePsiList(const QString &text);
    // "0.8,0.9,1": fractions 0..1; PatrolError naming `flag` otherwise.
    static std::vector<double> parseFractionList(const QString &flag, const QString &text);
    // The rows "Plan" (W of each ψ's plan) and "Bound" (its bound as a fraction) in the layout of
    // `patrol evaluate` (ComparisonTable), then one line per ψ with the counts, bound, gap and
    // whether the plan is optimal.
    static QString formatTable(const std::vector<PlanReport> &reports, const QString &format);

    static QString randomisedUsage();
    // `patrol plan --randomised ...` (arguments without --randomised).
    static int runRandomised(const QStringList &arguments);
    // The rows "Randomised" (W over the drawn episodes, §6.3 entropy), "Plan" and "Bound", then
    // the positional predictability of the mix beside the deterministic plan's, and the constraint.
    static QString formatRandomisedTable(const RandomisedPlanReport &report, const QString &format);
    static QString formatTradeOff(const std::vector<TradeOffPoint> &points);
};

} // namespace patrol::cli
