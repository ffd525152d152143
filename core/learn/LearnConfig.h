#pragma once

#include <QJsonObject>
#include <QString>

#include <vector>

namespace patrol {

enum class LearnAlgorithm { Vdppo, Ippo, Mappo };
enum class ValueMixer { Qmix, Vdn };
// Where VDPPO's value clip is centred: the old individual value (the reference, model-spec §7.5
// [QUIRK]) or the old mixed value Vtot.
enum class ValueClipCentre { OldIndividual, OldTotal };

QString toString(LearnAlgorithm algorithm);
QString toString(ValueMixer mixer);
// Throw PatrolError naming `field` when the text is not a known value.
LearnAlgorithm learnAlgorithmFromString(const QString &text, const QString &field = QStringLiteral("algorithm"));
ValueMixer valueMixerFromString(const QString &text, const QString &field = QStringLiteral("mixer"));

// Every hyperparameter of the learning core (model-spec §7). The defaults are the `paper` preset;
// `lean` is the CPU preset chosen by measurement (docs/training.md).
struct LearnConfig
{
    QString preset = QStringLiteral("paper");
    LearnAlgorithm algorithm = LearnAlgorithm::Vdppo;
    ValueMixer mixer = ValueMixer::Qmix;

    // Networks (§7.2).
    std::vector<int> encoderLayers{256, 256}; // actor FC layers, tanh
    int gruSize = 256;                        // 0: no GRU (feed-forward actor)
    std::vector<int> criticLayers{256, 256};  // critic FC layers, tanh
    int mixerEmbedding = 256;                 // QMIX embedding E
    // Scale node ids to [0,1] and log-compress the CRIMES/VISITS boxes (spec §9 #14: off = raw).
    bool normaliseObservations = false;
    // Append the episode time t/T to the critic's input (not the actor's): the return of a 50-step
    // episode depends strongly on t, which the observation does not show (spec: off).
    bool criticTimeInput = false;

    // Returns and loss (§7.4–7.5).
    double gamma = 0.99;
    double lambda = 0.95;
    double clip = 0.3;
    double valueClip = 2000.0;
    ValueClipCentre valueClipCentre = ValueClipCentre::OldIndividual;
    double valueLossCoeff = 1.0;
    double entropyCoeff = 0.01;
    double klInitial = 0.3;
    double klTarget = 0.01;

    // Schedule (§7.3, §7.6).
    int episodesPerIteration = 500;
    int epochs = 15;
    int minibatchSteps = 0; // agent-steps (rows) per minibatch; 0 = episodesPerIteration · T
    bool shuffleSequences = false; // false: contiguous blocks, block order reshuffled per epoch
    int sequenceLength = 0;        // GRU training sequence; 0 = 50 (VDPPO, IPPO) or 20 (MAPPO)
    double learningRate = 5e-4;
    // Linear schedules over the run's iterations (iteration 0 → the last one); < 0: constant.
    double learningRateFinal = -1.0;
    double entropyCoeffFinal = -1.0;
    // < 0: off. Else the entropy coefficient of each episode's first step (t = 0) instead of the
    // scheduled one: more exploration of the first move only (a lean option, not in the reference).
    double firstStepEntropyCoeff = -1.0;
    double firstStepEntropyCoeffFinal = -1.0; // < 0: constant; else linear to it over the run
    // > 0: exploring starts (a lean option, not in the reference). With the best start, each agent of
    // a training episode starts with this probability on a zone node drawn from its episode's
    // generator instead of its best-start node, so that patrols learn what distant hot cells are
    // worth; training evaluations and `evaluate` keep the best start. The probability falls
    // linearly to 0 at the fraction exploringStartsUntil of the run (in (0, 1]), so the end of the
    // run trains on the best start alone.
    double exploringStarts = 0.0;
    double exploringStartsUntil = 1.0;
    double adamEpsilon = 1e-8;
    // Stabilisers the reference does not have (§7.6: no gradient clipping), off in `paper`:
    // > 0: clip the gradient norm of the actor and of the critic side (critic + mixer) separately
    //      to this before each step (the value loss is orders of magnitude larger than the policy's);
    // > 0: end an iteration's epochs when a minibatch's KL to the rollout policy exceeds
    //      klEarlyStop · klTarget (that minibatch takes no step).
    double gradClipNorm = 0.0;
    double klEarlyStop = 0.0;

    // Run control.
    long long totalEnvSteps = 100'000'000;
    int checkpointEvery = 250;   // iterations; the last iteration always writes one
    int evaluationEvery = 0;     // iterations; 0 = about every 5 % of the run
    int evaluationEpisodes = 100;

    static LearnConfig paper();
    static LearnConfig lean();
    // "paper" or "lean"; throws PatrolError for other names.
    static LearnConfig fromPreset(const QString &name);

    // The sequence length actually used (resolves 0).
    int effectiveSequenceLength() const;
    int effectiveMinibatchSteps(int episodeLength) const;
    int effectiveEvaluationEvery(int iterations) const;
    // The scheduled values for iteration `iteration` (0-based) of `iterations`.
    double learningRateAt(int iteration, int iterations) const;
    double entropyCoeffAt(int iteration, int iterations) const;
    // The first step's coefficient at an iteration; < 0: off (the scheduled one applies).
    double firstStepEntropyCoeffAt(int iteration, int iterations) const;
    // The exploring-start probability of an iteration's rollout.
    double exploringStartsAt(int iteration, int iterations) const;

    QJsonObject toJson() const;
    // Missing keys keep their defaults; wrong types or values throw PatrolError naming the key.
    static LearnConfig fromJson(const QJsonObject &json);
    // Refuses what would break training: a learning rate that is NaN, infinite or not > 0, any
    // other non-finite number, a budget over kMaxEnvSteps. Throws PatrolError naming the key.
    // fromJson calls it; the trainer calls it again after the command-line flags.
    void validate() const;
    static constexpr long long kMaxEnvSteps = 1000000000000000LL; // 10^15

    friend bool operator==(const LearnConfig &, const LearnConfig &) = default;
};

} // namespace patrol
