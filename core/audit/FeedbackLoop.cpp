#include "FeedbackLoop.h"

#include "CellTable.h"
#include "Feedback.h"
#include "JsonFields.h"
#include "PatrolError.h"
#include "env/CoverageMetrics.h"
#include "env/PatrolGraph.h"
#include "eval/PolicyChoice.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>
#include <random>

namespace patrol {

namespace {

// Independent, reproducible streams: one per (seed, round, purpose).
enum FeedbackStream : uint32_t { CrimeDraws = 1, AcceptanceDraws = 2 };

std::mt19937_64 feedbackStream(uint64_t seed, int round, FeedbackStream stream)
{
    std::seed_seq seq{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(round), static_cast<uint32_t>(stream)};
    return std::mt19937_64(seq);
}

// Uniform in [0, 1) from the top 53 bits: the same on every standard library.
double feedbackUniform(std::mt19937_64 &rng)
{
    return static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

} // namespace

QJsonObject FeedbackSettings::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("rounds"), rounds);
    o.insert(QStringLiteral("policy"), policy);
    o.insert(QStringLiteral("seed"), QString::number(seed));
    o.insert(QStringLiteral("crimes_per_round"), crimesPerRound);
    return o;
}

QJsonObject FeedbackResult::toJson() const
{
    QJsonObject o;
    o.insert(QStringLiteral("rounds"), settings.rounds);
    o.insert(QStringLiteral("policy"), settings.policy);
    o.insert(QStringLiteral("seed"), QString::number(settings.seed));
    o.insert(QStringLiteral("crimes_per_round"), crimesPerRound);
    o.insert(QStringLiteral("drift"), toJsonArray(drift));
    o.insert(QStringLiteral("drift_corrected"), toJsonArray(driftCorrected));
    o.insert(QStringLiteral("final_drift"), finalDrift());
    o.insert(QStringLiteral("final_drift_corrected"), finalDriftCorrected());
    return o;
}

FeedbackPlanner FeedbackLoop::greedyPlanner(const ScenarioConfig &scenario)
{
    return [scenario](const PatrolGraph &estimated, uint64_t seed) {
        PolicyChoice choice = PolicyChoice::greedy(scenario);
        const EvaluationRequest request = choice.evaluationRequest(seed, 1);
        EvaluationResult result = EvaluationRunner::run(estimated, request, *choice.policy);
        return PlannedShift{std::move(result.runs), result.routes};
    };
}

double FeedbackLoop::totalVariation(const std::vector<double> &a, const std::vector<double> &b)
{
    double sa = 0.0, sb = 0.0;
    for (double v : a)
        sa += v;
    for (double v : b)
        sb += v;
    if (sa <= 0.0 || sb <= 0.0)
        return 0.0;
    double d = 0.0;
    for (size_t k = 0; k < std::min(a.size(), b.size()); ++k)
        d += std::abs(a[k] / sa - b[k] / sb);
    return 0.5 * d;
}

std::vector<double> FeedbackLoop::acceptanceProbabilities(const std::vector<double> &patrolShare)
{
    double most = 0.0;
    for (double p : patrolShare)
        most = std::max(most, 1.0 - p);
    std::vector<double> accept(patrolShare.size(), 1.0);
    if (most <= 0.0)
        return accept;
    for (size_t k = 0; k < patrolShare.size(); ++k)
        accept[k] = (1.0 - patrolShare[k]) / most;
    return accept;
}

FeedbackResult FeedbackLoop::run(const CellTable &cells, bool skipEdgesTowardNodeZero, const FeedbackPlanner &planner, const FeedbackSettings &settings,
                                 const PlannedShift *firstShift, Feedback *feedback)
{
    if (settings.rounds < 1)
        throw PatrolError(QStringLiteral("--feedback-rounds: expected at least 1 round, got %1").arg(settings.rounds));
    if (settings.crimesPerRound < 0)
        throw PatrolError(QStringLiteral("feedback loop: crimes per round must be >= 0, got %1").arg(settings.crimesPerRound));
    if (!planner)
        throw PatrolError(QStringLiteral("--feedback-policy %1: no planner to re-plan with").arg(settings.policy));

    // The true map over C (node order) and the cell table each round's estimate is written into.
    std::vector<int> zone;
    std::vector<double> truth;
    int recordedCrimes = 0;
    for (const GridCell &c : cells.cells()) {
        if (!c.zone)
            continue;
        zone.push_back(c.node);
        truth.push_back(c.est);
        recordedCrimes += c.crimes;
    }
    double truthTotal = 0.0;
    for (double t : truth)
        truthTotal += t;
    if (zone.empty() || !(truthTotal > 0.0))
        throw PatrolError(QStringLiteral("feedback loop: the zone cells carry no crime weight (Σ est = 0), so there is no true map to drift from"));
    std::vector<double> cumulative(truth.size());
    double running = 0.0;
    for (size_t k = 0; k < truth.size(); ++k) {
        running += truth[k] / truthTotal;
        cumulative[k] = running;
    }

    FeedbackResult result;
    result.settings = settings;
    result.crimesPerRound = settings.crimesPerRound > 0 ? settings.crimesPerRound : std::max(1, recordedCrimes);
    const int crimes = result.crimesPerRound;

    struct Arm
    {
        bool corrected = false;
        std::vector<double> weight; // w over C
        std::vector<double> *drift = nullptr;
    };
    std::vector<Arm> arms(2);
    arms[0].drift = &result.drift;
    arms[1].corrected = true;
    arms[1].drift = &result.driftCorrected;
    for (Arm &arm : arms) {
        arm.weight.resize(truth.size());
        for (size_t k = 0; k < truth.size(); ++k)
            arm.weight[k] = crimes * truth[k] / truthTotal;
        arm.drift->push_back(totalVariation(arm.weight, truth));
    }

    const int m = cells.size();
    std::vector<int> crimesOn(truth.size());
    for (int round = 1; round <= settings.rounds; ++round) {
        if (canceled(feedback))
            throw PatrolError(QStringLiteral("feedback loop: cancelled"));
        std::fill(crimesOn.begin(), crimesOn.end(), 0);
        std::mt19937_64 crimeRng = feedbackStream(settings.seed, round, CrimeDraws);
        for (int c = 0; c < crimes; ++c) {
            const double u = feedbackUniform(crimeRng);
            const auto it = std::upper_bound(cumulative.begin(), cumulative.end(), u);
            ++crimesOn[static_cast<size_t>(std::min<ptrdiff_t>(it - cumulative.begin(), static_cast<ptrdiff_t>(truth.size()) - 1))];
        }
        for (Arm &arm : arms) {
            PlannedShift planned;
            if (round == 1 && firstShift) {
                planned = *firstShift;
            } else {
                double total = 0.0;
                for (double w : arm.weight)
                    total += w;
                std::vector<GridCell> estimated = cells.cells();
                for (size_t k = 0; k < zone.size(); ++k)
                    estimated[static_cast<size_t>(zone[k])].est = total > 0.0 ? truthTotal * arm.weight[k] / total : 0.0;
                const PatrolGraph graph(CellTable(std::move(estimated)), skipEdgesTowardNodeZero);
                planned = planner(graph, settings.seed + static_cast<uint64_t>(round));
            }
            const std::vector<int> hits = CoverageMetrics::episodeHits(planned.runs, m);
            std::vector<double> share(zone.size(), 0.0);
            if (arm.corrected) {
                const std::vector<int64_t> counts = CoverageMetrics::routeOccurrences(planned.runs, m);
                int64_t total = 0;
                for (int v : zone)
                    total += counts[static_cast<size_t>(v)];
                for (size_t k = 0; k < zone.size(); ++k)
                    share[k] = total > 0 ? static_cast<double>(counts[static_cast<size_t>(zone[k])]) / static_cast<double>(total) : 0.0;
            }
            const std::vector<double> accept = acceptanceProbabilities(share);
            std::mt19937_64 acceptRng = feedbackStream(settings.seed, round, AcceptanceDraws);
            for (size_t k = 0; k < zone.size(); ++k) {
                if (hits[static_cast<size_t>(zone[k])] == 0)
                    continue; // nobody there: the crimes go unrecorded
                for (int c = 0; c < crimesOn[k]; ++c)
                    if (!arm.corrected || feedbackUniform(acceptRng) < accept[k])
                        arm.weight[k] += 1.0;
            }
            arm.drift->push_back(totalVariation(arm.weight, truth));
        }
        if (feedback)
            feedback->setProgress(100.0 * round / settings.rounds);
    }
    return result;
}

} // namespace patrol
