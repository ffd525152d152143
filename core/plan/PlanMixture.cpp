#include "PlanMixture.h"

#include "PatrolError.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <utility>

namespace patrol {

QString mixtureObjectiveName(MixtureObjective objective)
{
    return objective == MixtureObjective::Predictability ? QStringLiteral("predictability") : QStringLiteral("entropy-rate");
}

MixtureObjective mixtureObjectiveFromName(const QString &name, const QString &flag)
{
    if (name == QLatin1String("predictability"))
        return MixtureObjective::Predictability;
    if (name == QLatin1String("entropy-rate"))
        return MixtureObjective::EntropyRate;
    throw PatrolError(QStringLiteral("%1: expected predictability or entropy-rate, got \"%2\"").arg(flag, name));
}

QJsonObject MixtureResult::toJson() const
{
    QJsonObject o;
    QJsonArray w, c, r;
    for (double v : weights)
        w.append(v);
    for (double v : coverage)
        c.append(v);
    for (double v : required)
        r.append(v);
    o.insert(QStringLiteral("weights"), w);
    o.insert(QStringLiteral("expected_predictability"), predictability);
    o.insert(QStringLiteral("expected_entropy_rate"), entropyRate);
    o.insert(QStringLiteral("expected_W"), c);
    o.insert(QStringLiteral("required_W"), r);
    o.insert(QStringLiteral("constraint_met"), constraintMet);
    o.insert(QStringLiteral("iterations"), iterations);
    o.insert(QStringLiteral("support"), support);
    return o;
}

namespace {

// The objective's value and gradient over the pool.
class Objective
{
public:
    Objective(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<int> &starts, MixtureObjective kind)
        : m_kind(kind), m_plans(walks.size())
    {
        if (walks.empty())
            return;
        const size_t patrols = walks.front().size();
        const size_t steps = patrols > 0 ? walks.front().front().size() : 0;
        m_terms = static_cast<double>(patrols * steps);
        if (kind == MixtureObjective::Predictability) {
            // Per patrol and step, the plans grouped by the node they put the patrol on.
            for (size_t i = 0; i < patrols; ++i) {
                for (size_t t = 0; t < steps; ++t) {
                    std::map<int, std::vector<int>> byNode;
                    for (size_t p = 0; p < walks.size(); ++p)
                        byNode[walks[p][i][t]].push_back(static_cast<int>(p));
                    std::vector<std::vector<int>> groups;
                    for (auto &entry : byNode)
                        groups.push_back(std::move(entry.second));
                    m_groups.push_back(std::move(groups));
                }
            }
        } else {
            // Moves u → w, t = 0..T-1, counted per plan.
            std::map<std::pair<int, int>, int> pairIds;
            std::map<int, int> sourceIds;
            m_moves.resize(walks.size());
            for (size_t p = 0; p < walks.size(); ++p) {
                std::map<int, int> counts;
                for (size_t i = 0; i < patrols; ++i) {
                    int at = starts[i];
                    for (size_t t = 0; t < steps; ++t) {
                        const int to = walks[p][i][t];
                        const auto key = std::make_pair(at, to);
                        auto found = pairIds.find(key);
                        if (found == pairIds.end()) {
                            found = pairIds.emplace(key, static_cast<int>(m_pairSource.size())).first;
                            auto source = sourceIds.emplace(at, static_cast<int>(sourceIds.size())).first;
                            m_pairSource.push_back(source->second);
                        }
                        ++counts[found->second];
                        at = to;
                    }
                }
                for (const auto &[pair, count] : counts)
                    m_moves[p].emplace_back(pair, static_cast<double>(count));
            }
            m_sources = static_cast<int>(sourceIds.size());
        }
    }

    // f(w): the predictability, or minus the entropy rate; grad gets ∂f/∂w.
    double evaluate(const std::vector<double> &w, std::vector<double> *grad) const
    {
        if (grad)
            grad->assign(m_plans, 0.0);
        if (m_terms <= 0)
            return 0.0;
        if (m_kind == MixtureObjective::Predictability) {
            double sum = 0.0;
            for (const auto &groups : m_groups) {
                double most = -1.0;
                const std::vector<int> *arg = nullptr;
                for (const auto &g : groups) {
                    double mass = 0.0;
                    for (int p : g)
                        mass += w[static_cast<size_t>(p)];
                    if (mass > most) {
                        most = mass;
                        arg = &g;
                    }
                }
                sum += most;
                if (grad && arg)
                    for (int p : *arg)
                        (*grad)[static_cast<size_t>(p)] += 1.0 / m_terms;
            }
            return sum / m_terms;
        }
        std::vector<double> pair(m_pairSource.size(), 0.0), source(static_cast<size_t>(m_sources), 0.0);
        for (size_t p = 0; p < m_plans; ++p)
            for (const auto &[id, count] : m_moves[p]) {
                pair[static_cast<size_t>(id)] += w[p] * count;
                source[static_cast<size_t>(m_pairSource[static_cast<size_t>(id)])] += w[p] * count;
            }
        // H = (1/Σn) Σ_uw n_uw ln(n_u / n_uw), Σn = N·T whatever the weights; ∂H/∂n_uw = ln(n_u / n_uw) / Σn.
        std::vector<double> logRatio(pair.size(), 0.0);
        double h = 0.0;
        for (size_t id = 0; id < pair.size(); ++id) {
            if (pair[id] <= 0.0)
                continue;
            logRatio[id] = std::log(source[static_cast<size_t>(m_pairSource[id])] / pair[id]);
            h += pair[id] * logRatio[id];
        }
        if (grad)
            for (size_t p = 0; p < m_plans; ++p)
                for (const auto &[id, count] : m_moves[p])
                    (*grad)[p] -= count * logRatio[static_cast<size_t>(id)] / m_terms;
        return -h / m_terms;
    }

private:
    MixtureObjective m_kind;
    size_t m_plans;
    double m_terms = 0.0;
    std::vector<std::vector<std::vector<int>>> m_groups;         // predictability: [N·T][groups][plans]
    std::vector<std::vector<std::pair<int, double>>> m_moves;   // entropy rate: [P] (pair id, count)
    std::vector<int> m_pairSource;                              // pair id → source id
    int m_sources = 0;
};

} // namespace

double PlanMixture::predictability(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<double> &weights)
{
    return Objective(walks, {}, MixtureObjective::Predictability).evaluate(weights, nullptr);
}

double PlanMixture::entropyRate(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<int> &starts, const std::vector<double> &weights)
{
    return -Objective(walks, starts, MixtureObjective::EntropyRate).evaluate(weights, nullptr);
}

MixtureResult PlanMixture::solve(const std::vector<std::vector<std::vector<int>>> &walks, const std::vector<std::vector<double>> &coverage,
                                 const std::vector<double> &required, MixtureObjective objective, const std::vector<int> &starts, int iterations)
{
    const size_t plans = walks.size();
    if (plans == 0)
        throw PatrolError(QStringLiteral("randomised plan: the pool is empty"));
    if (coverage.size() != plans)
        throw PatrolError(QStringLiteral("randomised plan: %1 coverage rows for %2 plans").arg(coverage.size()).arg(plans));
    const size_t psis = required.size();
    for (const auto &row : coverage)
        if (row.size() != psis)
            throw PatrolError(QStringLiteral("randomised plan: a coverage row has %1 entries, expected %2").arg(row.size()).arg(psis));

    const Objective f(walks, starts, objective);
    const auto expected = [&](const std::vector<double> &w) {
        std::vector<double> c(psis, 0.0);
        for (size_t p = 0; p < plans; ++p)
            for (size_t j = 0; j < psis; ++j)
                c[j] += w[p] * coverage[p][j];
        return c;
    };
    const auto violation = [&](const std::vector<double> &w) {
        const std::vector<double> c = expected(w);
        double v = 0.0;
        for (size_t j = 0; j < psis; ++j)
            v = std::max(v, required[j] - c[j]);
        return v;
    };
    constexpr double kTolerance = 1e-9;

    std::vector<double> best;
    double bestValue = std::numeric_limits<double>::infinity(), leastViolation = std::numeric_limits<double>::infinity();
    std::vector<double> leastViolating;
    const auto consider = [&](const std::vector<double> &w, double value) {
        const double v = violation(w);
        if (v <= kTolerance && value < bestValue - 1e-15) {
            bestValue = value;
            best = w;
        }
        if (v < leastViolation) {
            leastViolation = v;
            leastViolating = w;
        }
    };
    for (size_t p = 0; p < plans; ++p) {
        std::vector<double> vertex(plans, 0.0);
        vertex[p] = 1.0;
        consider(vertex, f.evaluate(vertex, nullptr));
    }

    std::vector<double> w(plans, 1.0 / static_cast<double>(plans)), average(plans, 0.0), grad, mu(psis, 0.0);
    double averageMass = 0.0;
    for (int k = 0; k < iterations; ++k) {
        const double value = f.evaluate(w, &grad);
        consider(w, value);
        const double step = 2.0 / std::sqrt(k + 1.0);
        const std::vector<double> c = expected(w);
        for (size_t p = 0; p < plans; ++p)
            for (size_t j = 0; j < psis; ++j)
                grad[p] -= mu[j] * coverage[p][j];
        for (size_t j = 0; j < psis; ++j)
            mu[j] = std::max(0.0, mu[j] + 4.0 * step * (required[j] - c[j]));
        for (size_t p = 0; p < plans; ++p)
            average[p] += step * w[p];
        averageMass += step;
        // Exponentiated gradient, shifted by the least entry for a stable exponent.
        const double shift = *std::min_element(grad.begin(), grad.end());
        double total = 0.0;
        for (size_t p = 0; p < plans; ++p) {
            w[p] *= std::exp(-step * (grad[p] - shift));
            total += w[p];
        }
        for (size_t p = 0; p < plans; ++p)
            w[p] = std::max(w[p] / total, 1e-300);
    }
    if (averageMass > 0) {
        for (double &v : average)
            v /= averageMass;
        consider(average, f.evaluate(average, nullptr));
    }

    MixtureResult r;
    r.weights = best.empty() ? leastViolating : best;
    // Weights below 1e-9 are numerical dust of the exponentiated steps: drop them when the point stays feasible.
    std::vector<double> clean = r.weights;
    double mass = 0.0;
    for (double &v : clean) {
        if (v < 1e-9)
            v = 0.0;
        mass += v;
    }
    for (double &v : clean)
        v /= mass;
    if (best.empty() || violation(clean) <= kTolerance)
        r.weights = clean;
    r.iterations = iterations;
    r.predictability = predictability(walks, r.weights);
    r.entropyRate = entropyRate(walks, starts, r.weights);
    r.coverage = expected(r.weights);
    r.required = required;
    r.constraintMet = violation(r.weights) <= kTolerance;
    r.support = static_cast<int>(std::count_if(r.weights.begin(), r.weights.end(), [](double v) { return v >= 1e-6; }));
    return r;
}

} // namespace patrol
