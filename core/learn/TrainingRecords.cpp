#include "TrainingRecords.h"

namespace patrol {

QJsonObject IterationMetrics::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("type")] = QStringLiteral("iteration");
    o[QStringLiteral("iteration")] = iteration;
    o[QStringLiteral("env_steps")] = static_cast<double>(envSteps);
    o[QStringLiteral("reward_mean")] = rewardMean;
    o[QStringLiteral("reward_min")] = rewardMin;
    o[QStringLiteral("reward_max")] = rewardMax;
    o[QStringLiteral("policy_loss")] = policyLoss;
    o[QStringLiteral("value_loss")] = valueLoss;
    o[QStringLiteral("entropy")] = entropy;
    o[QStringLiteral("kl")] = kl;
    o[QStringLiteral("kl_coeff")] = klCoeff;
    o[QStringLiteral("clip_fraction")] = clipFraction;
    o[QStringLiteral("lr")] = learningRate;
    o[QStringLiteral("entropy_coeff")] = entropyCoeff;
    o[QStringLiteral("optimizer_steps")] = optimizerSteps;
    return o;
}

QJsonObject IterationMetrics::timingJson() const
{
    QJsonObject o;
    o[QStringLiteral("iteration")] = iteration;
    o[QStringLiteral("env_steps")] = static_cast<double>(envSteps);
    o[QStringLiteral("wall_s")] = wallSeconds;
    o[QStringLiteral("env_steps_per_s")] = envStepsPerSecond;
    o[QStringLiteral("rollout_s")] = rolloutSeconds;
    o[QStringLiteral("prepare_s")] = prepareSeconds;
    o[QStringLiteral("update_s")] = updateSeconds;
    return o;
}

QJsonObject EvaluationMetrics::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("type")] = baseline ? QStringLiteral("baseline") : QStringLiteral("evaluation");
    o[QStringLiteral("iteration")] = iteration;
    o[QStringLiteral("env_steps")] = static_cast<double>(envSteps);
    o[QStringLiteral("policy")] = baseline ? QStringLiteral("greedy") : (argmax ? QStringLiteral("argmax") : QStringLiteral("stochastic"));
    o[QStringLiteral("episodes")] = episodes;
    o[QStringLiteral("w3")] = w3;
    o[QStringLiteral("w5")] = w5;
    o[QStringLiteral("w10")] = w10;
    o[QStringLiteral("w20")] = w20;
    o[QStringLiteral("entropy")] = entropy;
    return o;
}

EvaluationMetrics EvaluationMetrics::fromJson(const QJsonObject &json)
{
    EvaluationMetrics m;
    m.baseline = json.value(QStringLiteral("type")).toString() == QLatin1String("baseline");
    m.argmax = json.value(QStringLiteral("policy")).toString() == QLatin1String("argmax");
    m.iteration = json.value(QStringLiteral("iteration")).toInt();
    m.envSteps = json.value(QStringLiteral("env_steps")).toInteger();
    m.episodes = json.value(QStringLiteral("episodes")).toInt();
    m.w3 = json.value(QStringLiteral("w3")).toDouble();
    m.w5 = json.value(QStringLiteral("w5")).toDouble();
    m.w10 = json.value(QStringLiteral("w10")).toDouble();
    m.w20 = json.value(QStringLiteral("w20")).toDouble();
    m.entropy = json.value(QStringLiteral("entropy")).toDouble();
    return m;
}

} // namespace patrol
