#pragma once

#include "env/EvaluationRunner.h"
#include "eval/ComparisonTable.h"
#include "eval/PolicyChoice.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>
#include <QString>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

namespace patrol {

class Feedback;
class PatrolGraph;
class PatrolPolicy;

// One method of the study: makes its policy for N patrols from the study's base scenario (agents
// already set to N), or returns std::nullopt when it cannot run with N (a trained network's input
// size fixes its N). May throw PatrolError.
struct StudyMethod
{
    QString name;
    QString losLabel;     // the comparison table's first column: "Greedy", or the trained L
    std::function<std::optional<PolicyChoice>(const ScenarioConfig &scenario, const PatrolGraph &graph)> make;
    // Instead of make: a method that records its episodes itself (a planner drawing its shifts),
    // for the scenario (agents set to N), the study's seed and episode count, reporting 0..100 and
    // stopping on `feedback`'s cancel (a PatrolError). std::nullopt: not with this N.
    std::function<std::optional<EvaluationResult>(const ScenarioConfig &scenario, const PatrolGraph &graph, uint64_t seed, int episodes,
                                                  Feedback *feedback)>
        evaluate;

    // The greedy baseline (PolicyChoice::greedy).
    static StudyMethod greedy();
    // A trained run folder, at the N it was trained for only: the network's input is
    // D = N + 2·(2L+1)², so a shared actor cannot be fed another N. `trainedScenario` is the run's
    // own (its config.json); the study's start mode replaces its start. Latest checkpoint, sampled.
    static StudyMethod trained(const QString &name, const QString &runDir, const ScenarioConfig &trainedScenario);
};

struct PatrolCountStudyConfig
{
    int minAgents = 1;                      // --agents 1..10
    int maxAgents = 10;
    std::vector<int> agentList;             // --agents 2,5,10: these N instead of min..max (ascending)

    std::vector<int> agentCounts() const;   // agentList, or min..max
    ScenarioConfig scenario;                // start mode, ν, α, η, ...; agents is set per point
    int episodes = 100;                     // S; a deterministic policy from the best start runs 1
    uint64_t seed = 1;                      // episode k seeded from (seed, k), as patrol evaluate

    void validate() const;                  // throws PatrolError naming the flag
    QJsonObject toJson() const;
};

// One point of a coverage curve.
struct StudyPoint
{
    int agents = 0;
    int episodes = 0;
    std::array<std::optional<double>, 4> w;    // ψ = 3, 5, 10, 20, rounded to 3 (as printed)
    std::array<std::optional<double>, 4> wRaw; // unrounded
    std::array<std::optional<Spread>, 4> spread; // per-episode fraction of Top_ψ covered
    double entropy = 0.0;                      // the paper's entropy
    double crimesSurveilled = 0.0;
};

// Coverage against N for one method, with the knee of each ψ's curve.
struct StudyCurve
{
    QString method;
    QString losLabel;
    std::vector<StudyPoint> points;            // ascending N; only the N the method can run with
    std::array<std::optional<int>, 4> knee;    // N at the knee of W_ψ (raw values), if any
    std::array<double, 4> kneeDistance{};      // y' − x' there (0..1; small: a weak knee), 0 without one
};

struct PatrolCountStudyResult
{
    PatrolCountStudyConfig config;
    std::vector<StudyCurve> curves;

    QJsonObject toJson() const;
    // One line per method and N: Method,Init,N,Episodes,W3,W5,W10,W20,Entropy,W3_raw,...,W20_raw,Knee
    // (Knee lists the ψ whose knee is at this N, e.g. "W3;W10"); header optional.
    QString toCsv(bool header = true) const;
    // Every point as a row of the comparison table (method × start × N).
    void appendTo(ComparisonTable &table) const;
};

// The paper's question "how many patrols does a zone need": every method for N = min..max.
class PatrolCountStudy
{
public:
    // Throws PatrolError for a bad config or "canceled". Progress: one step per (method, N).
    static PatrolCountStudyResult run(const PatrolGraph &graph, const PatrolCountStudyConfig &config,
                                      const std::vector<StudyMethod> &methods, Feedback *feedback = nullptr);

    // The knee of a curve y(x) (x ascending, at least 3 points): the point farthest from the chord
    // joining the first and last points, on the concave side, after scaling both axes to [0, 1]
    // (Kneedle, Satopää et al. 2011, without smoothing): with x' = (x − x₀)/(xₙ − x₀) and
    // y' = (y − y₀)/(yₙ − y₀), the knee is the x maximising y' − x' (the perpendicular distance to
    // the chord times √2), the smallest such x on a tie. There is none when y does not grow
    // (yₙ <= y₀) or no point lies above the chord (a straight or convex curve): more patrols keep
    // paying off at the same or a growing rate.
    // distance, when given, receives y' − x' at the knee (0 without one).
    static std::optional<int> knee(const std::vector<int> &x, const std::vector<double> &y, double *distance = nullptr);
};

} // namespace patrol
