#pragma once

#include <QJsonObject>

namespace patrol {

// One training iteration. Wall time and rate are measured, everything else is
// a deterministic function of the seed and thread count.
struct IterationMetrics
{
    int iteration = 0;
    long long envSteps = 0;
    double wallSeconds = 0.0;        // since the run (or resume) started
    double envStepsPerSecond = 0.0;  // of this iteration
    double rolloutSeconds = 0.0, prepareSeconds = 0.0, updateSeconds = 0.0; // phases of this iteration
    double rewardMean = 0.0, rewardMin = 0.0, rewardMax = 0.0; // episode reward Σ_t Σ_i R_i
    double policyLoss = 0.0, valueLoss = 0.0, entropy = 0.0, kl = 0.0;
    double klCoeff = 0.0;            // κ used by this iteration
    double clipFraction = 0.0;
    double learningRate = 0.0;
    double entropyCoeff = 0.0;       // the (scheduled) entropy coefficient used
    int optimizerSteps = 0;          // minibatch steps taken (fewer than epochs × minibatches with kl_early_stop)

    // The deterministic part (metrics.jsonl) and the timing part (timing.jsonl).
    QJsonObject toJson() const;
    QJsonObject timingJson() const;
};

// A periodic evaluation of the current policy (or the greedy baseline, once per run).
struct EvaluationMetrics
{
    int iteration = 0;
    long long envSteps = 0;
    bool baseline = false;  // true: the greedy baseline of the scenario
    bool argmax = false;
    int episodes = 0;
    double w3 = 0.0, w5 = 0.0, w10 = 0.0, w20 = 0.0, entropy = 0.0;

    QJsonObject toJson() const;
    // The inverse of toJson (missing keys keep their defaults).
    static EvaluationMetrics fromJson(const QJsonObject &json);
};

} // namespace patrol
