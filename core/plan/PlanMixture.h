#pragma once

#include <QJsonObject>
#include <QString>

#include <vector>

namespace patrol {

// What the distribution over a pool of plans is chosen for.
enum class MixtureObjective { Predictability, EntropyRate };
QString mixtureObjectiveName(MixtureObjective objective); // "predictability", "entropy-rate"
MixtureObjective mixtureObjectiveFromName(const QString &name, const QString &flag = QStringLiteral("--objective"));

// The weights of a mixed patrol strategy and what they give in expectation.
struct MixtureResult
{
    std::vector<double> weights;        // [P], on the simplex
    double predictability = 0.0;        // mean over patrols i and steps t of max_v Σ_p w_p [walk_p(i, t) = v]
    double entropyRate = 0.0;           // of the expected move matrix, nats per step
    std::vector<double> coverage;       // [Ψ] Σ_p w_p c_p,ψ
    std::vector<double> required;       // [Ψ]
    bool constraintMet = false;         // coverage ≥ required for every ψ (to 1e-9)
    int iterations = 0;
    int support = 0;                    // plans with weight ≥ 1e-6

    QJsonObject toJson() const;
};

// The distribution over a pool of plans (walks[p][i][t], positions at t = 1..T from common
// starts) that minimises the positional predictability, or maximises the entropy rate of the
// moves, subject to the expected coverage Σ_p w_p c_p,ψ ≥ required_ψ for each ψ.
//
// Both objectives are convex over the simplex (a mean of maxima of linear functions; minus a
// conditional entropy, which is concave in the joint move counts), so a plain primal–dual loop
// solves it: exponentiated-gradient steps on the Lagrangian f(w) − Σ μ_ψ (c_ψ·w − r_ψ), projected
// dual ascent on μ, step sizes shrinking as 1/√k. The answer is the best feasible point among the
// iterates, their running (step-weighted) average and the pool's single plans, so it is never
// worse than the best single feasible plan; without any feasible point it is the iterate of least
// violation, with constraintMet false.
class PlanMixture
{
public:
    static MixtureResult solve(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<std::vector<double>> &coverage,
                               const std::vector<double> &required, MixtureObjective objective, const std::vector<int> &starts,
                               int iterations = 3000);

    // The objectives at given weights (walks and starts as above).
    static double predictability(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<double> &weights);
    static double entropyRate(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<int> &starts,
                              const std::vector<double> &weights);
};

} // namespace patrol
