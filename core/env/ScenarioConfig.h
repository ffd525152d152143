#pragma once

#include <QJsonObject>
#include <QString>

#include <optional>

namespace patrol {

// How agents are placed on reset (model-spec §2.2).
enum class StartMode {
    Random, // each agent independently, uniform over the zone nodes, with replacement
    Best,   // agent i on the i-th zone node by est descending (N <= 30, deterministic)
    Hybrid, // [QUIRK] distinct nodes drawn among the 30 zone nodes of LOWEST est
};

QString startModeName(StartMode mode);            // "random", "best", "hybrid"
StartMode startModeFromName(const QString &name, const QString &flag = QStringLiteral("--init")); // throws PatrolError

// Every parameter of one patrol scenario (model-spec §2–4). Defaults are the paper's zone 3/9
// values. Serialises to JSON with the keys of toJson().
struct ScenarioConfig
{
    int agents = 5;          // N (flag --agents)
    int lineOfSight = 3;     // L (flag --los); L < 0 = full observation (§3.4); L <= 20
    int steps = 50;          // T
    StartMode start = StartMode::Random;
    double nu = -25.0;       // ν, out-of-zone reward; ν/2 is the low-interest penalty
    double eta = 10.0;       // η, normaliser of est / vis
    double alpha = 5.0;      // α⁻, exploration reward
    std::optional<double> alphaPlus; // α⁺; unset = 10·α (the reference's hard-coded factor)
    double phi = 10.0;       // φ, relevance threshold compared with est
    bool skipEdgesTowardNodeZero = true; // fidelity flag of §1.6 [QUIRK]

    double alphaPlusValue() const { return alphaPlus ? *alphaPlus : 10.0 * alpha; }
    bool fullObservation() const { return lineOfSight < 0; }
    int boxSide() const { return 2 * lineOfSight + 1; } // only meaningful for L >= 0
    // D = N + 2·(2L+1)². For L < 0 the size depends on the graph: use
    // PatrolGraph::observationSize(config) or BatchedPatrolEnv::observationSize().
    int observationSize() const;

    // Throws PatrolError naming the flag: N < 1, N > 30 with best/hybrid, N larger than the zone,
    // L > 20, T < 1, η == 0. zoneNodes < 0 skips the zone-size check.
    void validate(int zoneNodes = -1) const;

    QJsonObject toJson() const;
    static ScenarioConfig fromJson(const QJsonObject &object); // missing keys keep their defaults

    friend bool operator==(const ScenarioConfig &, const ScenarioConfig &) = default;
};

} // namespace patrol
