#include "LearnConfig.h"

#include "JsonFields.h"
#include "PatrolError.h"

#include <QJsonArray>

#include <algorithm>
#include <cmath>

namespace patrol {

QString toString(LearnAlgorithm algorithm)
{
    switch (algorithm) {
    case LearnAlgorithm::Vdppo: return QStringLiteral("vdppo");
    case LearnAlgorithm::Ippo: return QStringLiteral("ippo");
    case LearnAlgorithm::Mappo: return QStringLiteral("mappo");
    }
    return {};
}

QString toString(ValueMixer mixer)
{
    return mixer == ValueMixer::Qmix ? QStringLiteral("qmix") : QStringLiteral("vdn");
}

LearnAlgorithm learnAlgorithmFromString(const QString &text, const QString &field)
{
    const QString t = text.toLower();
    if (t == QLatin1String("vdppo"))
        return LearnAlgorithm::Vdppo;
    if (t == QLatin1String("ippo"))
        return LearnAlgorithm::Ippo;
    if (t == QLatin1String("mappo"))
        return LearnAlgorithm::Mappo;
    throw PatrolError(QStringLiteral("%1: expected vdppo, ippo or mappo, got \"%2\"").arg(field, text));
}

ValueMixer valueMixerFromString(const QString &text, const QString &field)
{
    const QString t = text.toLower();
    if (t == QLatin1String("qmix"))
        return ValueMixer::Qmix;
    if (t == QLatin1String("vdn"))
        return ValueMixer::Vdn;
    throw PatrolError(QStringLiteral("%1: expected qmix or vdn, got \"%2\"").arg(field, text));
}

LearnConfig LearnConfig::paper()
{
    return LearnConfig{};
}

LearnConfig LearnConfig::lean()
{
    // Chosen by measurement on the 2-core machine (docs/training.md, "The lean preset").
    LearnConfig c;
    c.preset = QStringLiteral("lean");
    c.encoderLayers = {64, 64};
    c.gruSize = 0;                // no GRU: W3 0.87 against 0.78 with a GRU of 64 at 1 M env steps, and faster
    c.criticLayers = {64, 64};
    c.criticTimeInput = true;     // the critic sees t/T (better W5–W20 at equal steps)
    c.mixer = ValueMixer::Vdn; // the QMIX hypernetworks on N·D inputs cost 2.4× the whole update here
    c.mixerEmbedding = 64;
    c.normaliseObservations = true;
    c.episodesPerIteration = 200;
    c.epochs = 4;
    c.minibatchSteps = 5000;
    c.shuffleSequences = true;
    c.learningRate = 1e-3;
    // The first move of each episode explores more early in the run (0.3 → 0): the patrol that
    // starts on a Top_3 node must learn to stay there (docs/training.md, "Time to quality").
    c.firstStepEntropyCoeff = 0.3;
    c.firstStepEntropyCoeffFinal = 0.0;
    c.gradClipNorm = 0.5;         // without these two, runs that had reached W3 0.99 fell apart late
    c.klEarlyStop = 2.0;
    // A fifth of the training patrols start on a random zone node, falling to none at 60 % of the
    // run: runs from the best start alone often never find the hot node 16 moves from every start
    // (docs/training.md, "Exploring starts").
    c.exploringStarts = 0.2;
    c.exploringStartsUntil = 0.6;
    c.totalEnvSteps = 8'000'000;  // 5.5–7 minutes on the 2 cores with --threads 2 (12 M did no better: docs/training.md)
    c.checkpointEvery = 50;
    return c;
}

LearnConfig LearnConfig::fromPreset(const QString &name)
{
    if (name == QLatin1String("paper"))
        return paper();
    if (name == QLatin1String("lean"))
        return lean();
    throw PatrolError(QStringLiteral("--preset: expected paper or lean, got \"%1\"").arg(name));
}

int LearnConfig::effectiveSequenceLength() const
{
    if (sequenceLength > 0)
        return sequenceLength;
    return algorithm == LearnAlgorithm::Mappo ? 20 : 50;
}

int LearnConfig::effectiveMinibatchSteps(int episodeLength) const
{
    return minibatchSteps > 0 ? minibatchSteps : episodesPerIteration * episodeLength;
}

int LearnConfig::effectiveEvaluationEvery(int iterations) const
{
    if (evaluationEvery > 0)
        return evaluationEvery;
    return std::max(1, static_cast<int>(std::lround(iterations / 20.0)));
}

namespace {

double linear(double start, double final, int iteration, int iterations)
{
    if (final < 0 || iterations <= 1)
        return start;
    const double f = std::clamp(static_cast<double>(iteration) / (iterations - 1), 0.0, 1.0);
    return start + (final - start) * f;
}

} // namespace

double LearnConfig::learningRateAt(int iteration, int iterations) const
{
    return linear(learningRate, learningRateFinal, iteration, iterations);
}

double LearnConfig::entropyCoeffAt(int iteration, int iterations) const
{
    return linear(entropyCoeff, entropyCoeffFinal, iteration, iterations);
}

double LearnConfig::firstStepEntropyCoeffAt(int iteration, int iterations) const
{
    return firstStepEntropyCoeff < 0 ? -1.0 : linear(firstStepEntropyCoeff, firstStepEntropyCoeffFinal, iteration, iterations);
}

double LearnConfig::exploringStartsAt(int iteration, int iterations) const
{
    if (exploringStarts <= 0)
        return 0.0;
    const double end = exploringStartsUntil * std::max(iterations, 1);
    return exploringStarts * std::max(0.0, 1.0 - iteration / end);
}

namespace {

const char *const kContext = "learn config";

[[noreturn]] void badKey(const QString &key, const QString &expected)
{
    throw PatrolError(QStringLiteral("%1: key \"%2\": expected %3").arg(QLatin1String(kContext), key, expected));
}

void readDouble(const QJsonObject &o, const QString &key, double &out)
{
    if (!o.contains(key))
        return;
    if (!o.value(key).isDouble())
        badKey(key, QStringLiteral("a number"));
    out = o.value(key).toDouble();
}

void readInt(const QJsonObject &o, const QString &key, int &out, int minimum)
{
    if (!o.contains(key))
        return;
    const double v = o.value(key).toDouble(std::nan(""));
    if (!o.value(key).isDouble() || v != std::floor(v) || v < minimum || v > 2e9)
        badKey(key, QStringLiteral("an integer >= %1").arg(minimum));
    out = static_cast<int>(v);
}

void readBool(const QJsonObject &o, const QString &key, bool &out)
{
    if (!o.contains(key))
        return;
    if (!o.value(key).isBool())
        badKey(key, QStringLiteral("true or false"));
    out = o.value(key).toBool();
}

void readLayers(const QJsonObject &o, const QString &key, std::vector<int> &out)
{
    if (!o.contains(key))
        return;
    if (!o.value(key).isArray())
        badKey(key, QStringLiteral("an array of layer widths"));
    std::vector<int> layers;
    for (const auto &v : o.value(key).toArray()) {
        if (!v.isDouble() || v.toInt() < 1)
            badKey(key, QStringLiteral("positive layer widths"));
        layers.push_back(v.toInt());
    }
    out = layers;
}

} // namespace

QJsonObject LearnConfig::toJson() const
{
    QJsonObject o;
    o[QStringLiteral("preset")] = preset;
    o[QStringLiteral("algorithm")] = toString(algorithm);
    o[QStringLiteral("mixer")] = toString(mixer);
    o[QStringLiteral("encoder_layers")] = toJsonArray(encoderLayers);
    o[QStringLiteral("gru_size")] = gruSize;
    o[QStringLiteral("critic_layers")] = toJsonArray(criticLayers);
    o[QStringLiteral("mixer_embedding")] = mixerEmbedding;
    o[QStringLiteral("normalise_observations")] = normaliseObservations;
    o[QStringLiteral("critic_time_input")] = criticTimeInput;
    o[QStringLiteral("gamma")] = gamma;
    o[QStringLiteral("lambda")] = lambda;
    o[QStringLiteral("clip")] = clip;
    o[QStringLiteral("value_clip")] = valueClip;
    o[QStringLiteral("value_clip_centre")] = valueClipCentre == ValueClipCentre::OldIndividual
        ? QStringLiteral("old_individual") : QStringLiteral("old_total");
    o[QStringLiteral("value_loss_coeff")] = valueLossCoeff;
    o[QStringLiteral("entropy_coeff")] = entropyCoeff;
    o[QStringLiteral("kl_initial")] = klInitial;
    o[QStringLiteral("kl_target")] = klTarget;
    o[QStringLiteral("episodes_per_iteration")] = episodesPerIteration;
    o[QStringLiteral("epochs")] = epochs;
    o[QStringLiteral("minibatch_steps")] = minibatchSteps;
    o[QStringLiteral("shuffle_sequences")] = shuffleSequences;
    o[QStringLiteral("sequence_length")] = sequenceLength;
    o[QStringLiteral("learning_rate")] = learningRate;
    o[QStringLiteral("learning_rate_final")] = learningRateFinal;
    o[QStringLiteral("entropy_coeff_final")] = entropyCoeffFinal;
    o[QStringLiteral("first_step_entropy_coeff")] = firstStepEntropyCoeff;
    o[QStringLiteral("first_step_entropy_coeff_final")] = firstStepEntropyCoeffFinal;
    o[QStringLiteral("exploring_starts")] = exploringStarts;
    o[QStringLiteral("exploring_starts_until")] = exploringStartsUntil;
    o[QStringLiteral("adam_epsilon")] = adamEpsilon;
    o[QStringLiteral("grad_clip_norm")] = gradClipNorm;
    o[QStringLiteral("kl_early_stop")] = klEarlyStop;
    o[QStringLiteral("total_env_steps")] = static_cast<double>(totalEnvSteps);
    o[QStringLiteral("checkpoint_every")] = checkpointEvery;
    o[QStringLiteral("evaluation_every")] = evaluationEvery;
    o[QStringLiteral("evaluation_episodes")] = evaluationEpisodes;
    return o;
}

LearnConfig LearnConfig::fromJson(const QJsonObject &o)
{
    LearnConfig c;
    if (o.contains(QStringLiteral("preset"))) {
        if (!o.value(QStringLiteral("preset")).isString())
            badKey(QStringLiteral("preset"), QStringLiteral("a string"));
        c.preset = o.value(QStringLiteral("preset")).toString();
    }
    if (o.contains(QStringLiteral("algorithm")))
        c.algorithm = learnAlgorithmFromString(o.value(QStringLiteral("algorithm")).toString(),
                                               QStringLiteral("learn config: key \"algorithm\""));
    if (o.contains(QStringLiteral("mixer")))
        c.mixer = valueMixerFromString(o.value(QStringLiteral("mixer")).toString(),
                                       QStringLiteral("learn config: key \"mixer\""));
    readLayers(o, QStringLiteral("encoder_layers"), c.encoderLayers);
    readInt(o, QStringLiteral("gru_size"), c.gruSize, 0);
    readLayers(o, QStringLiteral("critic_layers"), c.criticLayers);
    readInt(o, QStringLiteral("mixer_embedding"), c.mixerEmbedding, 1);
    readBool(o, QStringLiteral("normalise_observations"), c.normaliseObservations);
    readBool(o, QStringLiteral("critic_time_input"), c.criticTimeInput);
    readDouble(o, QStringLiteral("gamma"), c.gamma);
    readDouble(o, QStringLiteral("lambda"), c.lambda);
    readDouble(o, QStringLiteral("clip"), c.clip);
    readDouble(o, QStringLiteral("value_clip"), c.valueClip);
    if (o.contains(QStringLiteral("value_clip_centre"))) {
        const QString v = o.value(QStringLiteral("value_clip_centre")).toString();
        if (v == QLatin1String("old_individual"))
            c.valueClipCentre = ValueClipCentre::OldIndividual;
        else if (v == QLatin1String("old_total"))
            c.valueClipCentre = ValueClipCentre::OldTotal;
        else
            badKey(QStringLiteral("value_clip_centre"), QStringLiteral("old_individual or old_total"));
    }
    readDouble(o, QStringLiteral("value_loss_coeff"), c.valueLossCoeff);
    readDouble(o, QStringLiteral("entropy_coeff"), c.entropyCoeff);
    readDouble(o, QStringLiteral("kl_initial"), c.klInitial);
    readDouble(o, QStringLiteral("kl_target"), c.klTarget);
    readInt(o, QStringLiteral("episodes_per_iteration"), c.episodesPerIteration, 1);
    readInt(o, QStringLiteral("epochs"), c.epochs, 1);
    readInt(o, QStringLiteral("minibatch_steps"), c.minibatchSteps, 0);
    readBool(o, QStringLiteral("shuffle_sequences"), c.shuffleSequences);
    readInt(o, QStringLiteral("sequence_length"), c.sequenceLength, 0);
    readDouble(o, QStringLiteral("learning_rate"), c.learningRate);
    readDouble(o, QStringLiteral("learning_rate_final"), c.learningRateFinal);
    readDouble(o, QStringLiteral("entropy_coeff_final"), c.entropyCoeffFinal);
    readDouble(o, QStringLiteral("first_step_entropy_coeff"), c.firstStepEntropyCoeff);
    readDouble(o, QStringLiteral("first_step_entropy_coeff_final"), c.firstStepEntropyCoeffFinal);
    readDouble(o, QStringLiteral("exploring_starts"), c.exploringStarts);
    readDouble(o, QStringLiteral("exploring_starts_until"), c.exploringStartsUntil);
    readDouble(o, QStringLiteral("adam_epsilon"), c.adamEpsilon);
    readDouble(o, QStringLiteral("grad_clip_norm"), c.gradClipNorm);
    readDouble(o, QStringLiteral("kl_early_stop"), c.klEarlyStop);
    if (o.contains(QStringLiteral("total_env_steps"))) {
        const double v = o.value(QStringLiteral("total_env_steps")).toDouble(-1);
        // Checked before the conversion: a double beyond long long's range has no integer value.
        if (!(v >= 1 && v <= static_cast<double>(kMaxEnvSteps)) || v != std::floor(v))
            badKey(QStringLiteral("total_env_steps"), QStringLiteral("an integer from 1 to %1").arg(kMaxEnvSteps));
        c.totalEnvSteps = static_cast<long long>(v);
    }
    readInt(o, QStringLiteral("checkpoint_every"), c.checkpointEvery, 1);
    readInt(o, QStringLiteral("evaluation_every"), c.evaluationEvery, 0);
    readInt(o, QStringLiteral("evaluation_episodes"), c.evaluationEpisodes, 1);
    if (c.encoderLayers.empty())
        badKey(QStringLiteral("encoder_layers"), QStringLiteral("at least one layer"));
    if (c.criticLayers.empty())
        badKey(QStringLiteral("critic_layers"), QStringLiteral("at least one layer"));
    c.validate();
    return c;
}

void LearnConfig::validate() const
{
    const auto got = [](double v) { return QStringLiteral(", got %1").arg(v); };
    if (!(std::isfinite(learningRate) && learningRate > 0))
        badKey(QStringLiteral("learning_rate"), QStringLiteral("a finite number > 0") + got(learningRate));
    if (!std::isfinite(learningRateFinal)) // < 0: no schedule
        badKey(QStringLiteral("learning_rate_final"), QStringLiteral("a finite number") + got(learningRateFinal));
    if (!(std::isfinite(adamEpsilon) && adamEpsilon > 0))
        badKey(QStringLiteral("adam_epsilon"), QStringLiteral("a finite number > 0") + got(adamEpsilon));
    const std::pair<const char *, double> numbers[] = {
        {"gamma", gamma}, {"lambda", lambda}, {"clip", clip}, {"value_clip", valueClip}, {"value_loss_coeff", valueLossCoeff},
        {"entropy_coeff", entropyCoeff}, {"kl_initial", klInitial}, {"kl_target", klTarget}, {"entropy_coeff_final", entropyCoeffFinal},
        {"first_step_entropy_coeff", firstStepEntropyCoeff}, {"first_step_entropy_coeff_final", firstStepEntropyCoeffFinal},
        {"grad_clip_norm", gradClipNorm}, {"kl_early_stop", klEarlyStop}};
    for (const auto &[key, value] : numbers) {
        if (!std::isfinite(value))
            badKey(QLatin1String(key), QStringLiteral("a finite number") + got(value));
    }
    if (!(exploringStarts >= 0 && exploringStarts <= 1))
        badKey(QStringLiteral("exploring_starts"), QStringLiteral("a probability from 0 to 1") + got(exploringStarts));
    if (!(exploringStartsUntil > 0 && exploringStartsUntil <= 1))
        badKey(QStringLiteral("exploring_starts_until"), QStringLiteral("a fraction of the run, > 0 and at most 1") + got(exploringStartsUntil));
    if (totalEnvSteps < 1 || totalEnvSteps > kMaxEnvSteps)
        badKey(QStringLiteral("total_env_steps"), QStringLiteral("an integer from 1 to %1, got %2").arg(kMaxEnvSteps).arg(totalEnvSteps));
}

} // namespace patrol
