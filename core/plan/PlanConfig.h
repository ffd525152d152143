#pragma once

#include <QJsonObject>
#include <QString>

#include <cstdint>

namespace patrol {

// What a plan maximises over Top_ψ (model-spec §6.2): the number of nodes covered, or their
// estimated crimes σ = Σ est.
enum class PlanObjective { Top, Sigma };
// Which nodes an episode covers (model-spec §6.1): the post-step nodes only (trained policies,
// a start counts only when a patrol is on it again), or the start nodes too (the greedy).
enum class PlanConvention { PostStep, WithStarts };

QString planObjectiveName(PlanObjective objective);      // "top", "sigma"
QString planConventionName(PlanConvention convention);   // "post-step", "with-starts"
PlanObjective planObjectiveFromName(const QString &name, const QString &flag = QStringLiteral("--objective"));
PlanConvention planConventionFromName(const QString &name, const QString &flag = QStringLiteral("--convention"));

// Settings of one plan (one ψ, one set of starts). The search and the bound stop at their
// iteration counts, so that the same seed gives the same plan; `seconds` is a hard cap on top
// (a plan cut by it says so in PlanResult::timeLimited and may then differ from run to run).
struct PlanConfig
{
    int psi = 3;
    PlanObjective objective = PlanObjective::Top;
    PlanConvention convention = PlanConvention::PostStep;
    double seconds = 10.0;        // wall-clock cap of one plan: search and bound together
    uint64_t seed = 1;            // the search's own generator (shakes)
    int searchIterations = 3000;  // iterated-local-search rounds (shake + local search)
    int boundIterations = 400;    // subgradient steps of the Lagrangian bound B1
    int ngSize = 8;               // ng-route memory: the nearest Top_ψ nodes each node remembers (0..12)

    // Throws PatrolError naming the field for a value out of range.
    void validate() const;
    QJsonObject toJson() const;
    static PlanConfig fromJson(const QJsonObject &object); // missing keys keep their defaults

    friend bool operator==(const PlanConfig &, const PlanConfig &) = default;
};

} // namespace patrol
