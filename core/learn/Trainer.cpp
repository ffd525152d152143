#include "Trainer.h"

#include "Checkpoint.h"
#include "Feedback.h"
#include "Gae.h"
#include "JointObservation.h"
#include "PatrolError.h"
#include "PolicyEvaluation.h"
#include "PolicyModel.h"
#include "RolloutCollector.h"
#include "TrainedPolicy.h"
#include "env/PatrolGraph.h"

#include <QCryptographicHash>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSaveFile>
#include <QtGlobal>

#include <torch/torch.h>
#include <torch/version.h>

#include <malloc.h>

#include <algorithm>
#include <future>
#include <optional>
#include <cmath>
#include <random>
#include <sstream>

namespace patrol {

int TrainerSettings::intraOpThreads() const
{
    return threadSplit == ThreadSplit::ActorCritic ? std::max(1, threads / 2) : std::max(1, threads);
}

QString toString(ThreadSplit split)
{
    return split == ThreadSplit::ActorCritic ? QStringLiteral("actor-critic") : QStringLiteral("intra-op");
}

ThreadSplit threadSplitFromString(const QString &text, const QString &field)
{
    if (text == QLatin1String("actor-critic"))
        return ThreadSplit::ActorCritic;
    if (text == QLatin1String("intra-op"))
        return ThreadSplit::IntraOp;
    throw PatrolError(QStringLiteral("%1: expected actor-critic or intra-op, got \"%2\"").arg(field, text));
}

void tuneForTraining(int threads)
{
    mallopt(M_MMAP_THRESHOLD, 256 * 1024 * 1024);
    mallopt(M_TRIM_THRESHOLD, 1024 * 1024 * 1024);
    at::set_num_threads(std::max(1, threads));
}

namespace {

QString rngToString(const std::mt19937_64 &rng)
{
    std::ostringstream s;
    s << rng;
    return QString::fromStdString(s.str());
}

void rngFromString(std::mt19937_64 &rng, const QString &text)
{
    std::istringstream s(text.toStdString());
    s >> rng;
}

// Fisher–Yates with our own generator (identical on every platform).
std::vector<int64_t> permutation(int64_t n, std::mt19937_64 &rng)
{
    std::vector<int64_t> p(static_cast<size_t>(n));
    for (int64_t i = 0; i < n; ++i)
        p[static_cast<size_t>(i)] = i;
    for (int64_t i = n - 1; i > 0; --i) {
        const auto j = static_cast<int64_t>(rng() % static_cast<uint64_t>(i + 1));
        std::swap(p[static_cast<size_t>(i)], p[static_cast<size_t>(j)]);
    }
    return p;
}

QByteArray sha256OfFile(const QString &path)
{
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("--cells %1: cannot read the file").arg(path));
    QCryptographicHash h(QCryptographicHash::Sha256);
    h.addData(&f);
    return h.result().toHex();
}

void appendLine(const QString &path, const QJsonObject &o)
{
    QFile f(path);
    if (!f.open(QIODevice::WriteOnly | QIODevice::Append))
        throw PatrolError(QStringLiteral("run folder: cannot append to %1").arg(path));
    f.write(QJsonDocument(o).toJson(QJsonDocument::Compact));
    f.write("\n");
}

// Keeps the lines whose "iteration" is <= `iteration` (resume drops what came after the checkpoint).
void truncateJsonLines(const QString &path, int iteration)
{
    QFile f(path);
    if (!f.exists())
        return;
    if (!f.open(QIODevice::ReadOnly))
        throw PatrolError(QStringLiteral("run folder: cannot read %1").arg(path));
    QByteArray kept;
    for (const QByteArray &line : f.readAll().split('\n')) {
        if (line.trimmed().isEmpty())
            continue;
        const auto doc = QJsonDocument::fromJson(line);
        if (doc.isObject() && doc.object().value(QStringLiteral("iteration")).toInt() <= iteration)
            kept += line + '\n';
    }
    f.close();
    QSaveFile out(path);
    if (!out.open(QIODevice::WriteOnly))
        throw PatrolError(QStringLiteral("run folder: cannot rewrite %1").arg(path));
    out.write(kept);
    if (!out.commit())
        throw PatrolError(QStringLiteral("run folder: cannot rewrite %1").arg(path));
}

bool allFinite(torch::nn::Module &m)
{
    for (const auto &p : m.parameters()) {
        if (!torch::isfinite(p).all().item<bool>())
            return false;
    }
    return true;
}

struct UpdateStats
{
    double policyLoss = 0, valueLoss = 0, entropy = 0, kl = 0, clipFraction = 0;
    int minibatches = 0; // evaluated
    int steps = 0;       // optimiser steps taken (fewer with klEarlyStop)
    bool nonFinite = false;
    bool canceled = false;
};

// The prepared training batch: sequences q = (e·N + i)·C + c of length L.
struct TrainingBatch
{
    torch::Tensor obs; // normalised network input (PolicyModel::normalise)
    torch::Tensor masks, actions, logpOld, logitsOld, advantages, returns, clipCentre, valid;
    torch::Tensor time;          // [Q, L] t/T, only with criticTimeInput
    torch::Tensor individualOld; // [Q, L] VDPPO: v_i,old (mixer input of the other agents)
    torch::Tensor hidden;        // [Q, H] or undefined
    int64_t sequences = 0;
};

} // namespace

struct Trainer::Private
{
    TrainerSettings settings;
    CellTable cells;
    PatrolGraph graph;
    ModelShape shape;
    int observationSize = 0;
    PolicyModel model{nullptr};
    std::unique_ptr<torch::optim::Adam> optimizer;
    std::unique_ptr<RolloutCollector> collector;
    std::mt19937_64 shuffleRng;
    double klCoeff = 0.3;
    int iteration = 0;
    long long envSteps = 0;
    int totalIterations = 0;
    bool baselineDone = false;
    std::function<void(const QJsonObject &)> callback;
    QString cellsSha;
    TrainResult result;

    QString metricsPath() const { return settings.runDir + QStringLiteral("/metrics.jsonl"); }
    QString timingPath() const { return settings.runDir + QStringLiteral("/timing.jsonl"); }

    CheckpointState state() const
    {
        CheckpointState s;
        s.iteration = iteration;
        s.envSteps = envSteps;
        s.klCoeff = klCoeff;
        s.scenario = settings.scenario;
        s.learn = settings.learn;
        s.shape = shape;
        s.seed = settings.seed;
        s.shuffleRngState = rngToString(shuffleRng);
        s.extra[QStringLiteral("cells_sha256")] = cellsSha;
        s.extra[QStringLiteral("baseline_done")] = baselineDone;
        return s;
    }

    void emitRecord(const QJsonObject &o, bool toMetrics = true)
    {
        if (toMetrics)
            appendLine(metricsPath(), o);
        if (callback)
            callback(o);
    }

    void writeConfig()
    {
        QJsonObject o;
        o[QStringLiteral("scenario")] = settings.scenario.toJson();
        o[QStringLiteral("preset")] = settings.learn.preset;
        o[QStringLiteral("learn")] = settings.learn.toJson();
        o[QStringLiteral("seed")] = QString::number(settings.seed);
        o[QStringLiteral("threads")] = settings.threads;
        o[QStringLiteral("thread_split")] = toString(settings.threadSplit);
        QJsonObject versions;
        versions[QStringLiteral("patrol")] = QStringLiteral(PATROL_VERSION);
        versions[QStringLiteral("libtorch")] = QStringLiteral(TORCH_VERSION);
        versions[QStringLiteral("qt")] = QString::fromLatin1(qVersion());
        o[QStringLiteral("versions")] = versions;
        QJsonObject cellsInfo;
        cellsInfo[QStringLiteral("path")] = QFileInfo(settings.cellsPath).absoluteFilePath();
        cellsInfo[QStringLiteral("sha256")] = cellsSha;
        cellsInfo[QStringLiteral("nodes")] = graph.nodeCount();
        cellsInfo[QStringLiteral("zone_nodes")] = graph.zoneNodeCount();
        o[QStringLiteral("cells")] = cellsInfo;
        o[QStringLiteral("observation_size")] = observationSize;
        QSaveFile f(settings.runDir + QStringLiteral("/config.json"));
        if (!f.open(QIODevice::WriteOnly))
            throw PatrolError(QStringLiteral("--out %1: run folder is not writable").arg(settings.runDir));
        f.write(QJsonDocument(o).toJson(QJsonDocument::Indented));
        if (!f.commit())
            throw PatrolError(QStringLiteral("--out %1: run folder is not writable").arg(settings.runDir));
    }

    TrainingBatch prepare(const RolloutBatch &batch);
    UpdateStats update(const TrainingBatch &b, const Feedback *feedback);
    EvaluationMetrics evaluate(bool baseline);
};

TrainingBatch Trainer::Private::prepare(const RolloutBatch &batch)
{
    torch::NoGradGuard noGrad;
    const auto &learn = settings.learn;
    const int n = shape.agents;
    const int d = observationSize;
    const int t = settings.scenario.steps;
    const int64_t rows = batch.observations.size(0);
    const int l = std::min(learn.effectiveSequenceLength(), t);
    const int c = (t + l - 1) / l;
    const int tp = c * l;

    const auto input = model->normalise(batch.observations); // network input, normalised once per iteration
    // t/T of every step (the critic's time input, when the config asks for it).
    const auto time = model->criticTimeInput() ? (torch::arange(t, torch::kFloat32) / t).unsqueeze(0).expand({rows, t}).contiguous() : torch::Tensor();
    const auto rowIds = torch::arange(rows, torch::kInt64);
    const int64_t chunkRows = 256;
    torch::Tensor individual, baseline;
    if (learn.algorithm == LearnAlgorithm::Mappo) {
        const auto order = centralOrder(n);
        std::vector<torch::Tensor> parts;
        for (int64_t r0 = 0; r0 < rows; r0 += chunkRows) {
            const auto ids = rowIds.slice(0, r0, std::min(rows, r0 + chunkRows));
            auto joint = gatherJoint(input, ids, order, n, 1);
            parts.push_back(model->valueNormalised(joint.view({ids.size(0), t, n * d}), time.defined() ? time.slice(0, r0, r0 + ids.size(0)) : time));
        }
        baseline = torch::cat(parts, 0);
    } else {
        individual = model->valueNormalised(input, time);
        baseline = individual;
        if (learn.algorithm == LearnAlgorithm::Vdppo) {
            const auto order = agentRelativeOrder(n);
            const auto vPer = individual.unsqueeze(-1);
            std::vector<torch::Tensor> parts;
            for (int64_t r0 = 0; r0 < rows; r0 += chunkRows) {
                const auto ids = rowIds.slice(0, r0, std::min(rows, r0 + chunkRows));
                const auto b = ids.size(0);
                auto state = model->hasQmix() ? gatherJoint(input, ids, order, n, 1).view({b * t, n * d}) : torch::Tensor();
                auto values = gatherJoint(vPer, ids, order, n, 1).view({b * t, n});
                parts.push_back(model->mixNormalised(values, state).view({b, t}));
            }
            baseline = torch::cat(parts, 0);
        }
    }
    auto gae = computeGae(batch.rewards, baseline, learn.gamma, learn.lambda);
    auto adv = standardiseAdvantages(gae.advantages).to(torch::kFloat32);
    auto ret = gae.returns.to(torch::kFloat32);

    torch::Tensor centre = baseline;
    if (learn.algorithm == LearnAlgorithm::Vdppo && learn.valueClipCentre == ValueClipCentre::OldIndividual)
        centre = individual; // [QUIRK] model-spec §7.5

    auto pad = [&](const torch::Tensor &x) {
        if (tp == t)
            return x.contiguous();
        std::vector<int64_t> shape(x.sizes().begin(), x.sizes().end());
        shape[1] = tp - t;
        return torch::cat({x, torch::zeros(shape, x.options())}, 1).contiguous();
    };
    auto toSeq = [&](const torch::Tensor &x) {
        auto p = pad(x);
        std::vector<int64_t> shape{rows * c, l};
        for (int64_t k = 2; k < p.dim(); ++k)
            shape.push_back(p.size(k));
        return p.view(shape);
    };
    TrainingBatch b;
    b.obs = toSeq(input);
    b.masks = toSeq(batch.masks);
    b.actions = toSeq(batch.actions);
    b.logpOld = toSeq(batch.logProbs);
    b.logitsOld = toSeq(batch.logits);
    b.advantages = toSeq(adv);
    b.returns = toSeq(ret);
    b.clipCentre = toSeq(centre);
    b.valid = toSeq(torch::ones({rows, t}));
    if (time.defined())
        b.time = toSeq(time);
    if (individual.defined())
        b.individualOld = toSeq(individual);
    if (batch.chunkHidden.defined())
        b.hidden = batch.chunkHidden.reshape({rows * c, batch.chunkHidden.size(2)});
    b.sequences = rows * c;
    return b;
}

UpdateStats Trainer::Private::update(const TrainingBatch &b, const Feedback *feedback)
{
    const auto &learn = settings.learn;
    const int n = shape.agents;
    const int d = observationSize;
    const int l = static_cast<int>(b.obs.size(1));
    const int c = (settings.scenario.steps + l - 1) / l;
    const int64_t q = b.sequences;
    const int64_t perBlock = std::clamp<int64_t>(learn.effectiveMinibatchSteps(settings.scenario.steps) / l, 1, q);
    const int64_t blocks = std::max<int64_t>(1, q / perBlock);
    const auto relative = agentRelativeOrder(n);
    const auto central = centralOrder(n);
    const float clip = static_cast<float>(learn.clip);
    const double vclip = learn.valueClip;
    const double entropyCoeff = learn.entropyCoeffAt(iteration, totalIterations);
    const double firstStepEntropyCoeff = learn.firstStepEntropyCoeffAt(iteration, totalIterations);
    const bool splitActorCritic = settings.threads >= 2 && settings.threadSplit == ThreadSplit::ActorCritic;
    const double klStop = learn.klEarlyStop > 0 ? learn.klEarlyStop * learn.klTarget : 0.0;
    const auto actorParameters = model->actorParameters();
    const auto criticParameters = model->criticSideParameters();

    UpdateStats stats;
    bool stopped = false;
    for (int epoch = 0; epoch < learn.epochs && !stopped; ++epoch) {
        std::vector<torch::Tensor> blockIds;
        if (learn.shuffleSequences) {
            auto perm = permutation(q, shuffleRng);
            auto permT = torch::from_blob(perm.data(), {q}, torch::kInt64).clone();
            for (int64_t k = 0; k < blocks; ++k)
                blockIds.push_back(permT.slice(0, k * perBlock, (k + 1) * perBlock));
        } else {
            for (int64_t k : permutation(blocks, shuffleRng))
                blockIds.push_back(torch::arange(k * perBlock, (k + 1) * perBlock, torch::kInt64));
        }
        for (const auto &ids : blockIds) {
            if (canceled(feedback)) {
                stats.canceled = true;
                return stats;
            }
            const auto bs = ids.size(0);
            auto obs = b.obs.index_select(0, ids);
            auto valid = b.valid.index_select(0, ids);
            const auto count = valid.sum();
            auto mean = [&](const torch::Tensor &x) { return (x * valid).sum() / count; };

            // The critic side (critic and mixer parameters) and the actor side share no parameters,
            // so their losses are back-propagated separately: on two threads with the actor-critic
            // split, one after the other otherwise. The gradients are the same either way.
            auto criticSide = [&]() -> torch::Tensor {
                const auto time = b.time.defined() ? b.time.index_select(0, ids) : torch::Tensor();
                torch::Tensor predicted;
                if (learn.algorithm == LearnAlgorithm::Vdppo) {
                    auto vNew = model->valueNormalised(obs, time);
                    auto others = gatherJoint(b.individualOld.unsqueeze(-1), ids, relative, n, c).view({bs, l, n});
                    auto values = torch::cat({vNew.unsqueeze(-1), others.slice(2, 1, n)}, -1);
                    auto state = model->hasQmix() ? gatherJoint(b.obs, ids, relative, n, c).view({bs * l, n * d}) : torch::Tensor();
                    predicted = model->mixNormalised(values.view({bs * l, n}), state).view({bs, l});
                } else if (learn.algorithm == LearnAlgorithm::Ippo) {
                    predicted = model->valueNormalised(obs, time);
                } else {
                    auto state = gatherJoint(b.obs, ids, central, n, c).view({bs, l, n * d});
                    predicted = model->valueNormalised(state, time);
                }
                auto ret = b.returns.index_select(0, ids);
                auto centre = b.clipCentre.index_select(0, ids);
                auto vf1 = (predicted - ret).pow(2);
                auto clipped = centre + torch::clamp(predicted - centre, -vclip, vclip);
                auto vf2 = (clipped - ret).pow(2);
                auto valueLoss = mean(torch::max(vf1, vf2));
                (learn.valueLossCoeff * valueLoss).backward();
                return valueLoss.detach();
            };

            optimizer->zero_grad();
            std::future<torch::Tensor> criticFuture;
            if (splitActorCritic)
                criticFuture = std::async(std::launch::async, [&] {
                    at::init_num_threads(); // this thread's intra-op count (OpenMP settings are per thread)
                    return criticSide();
                });
            torch::Tensor valueLoss;
            if (!splitActorCritic)
                valueLoss = criticSide();

            auto masks = b.masks.index_select(0, ids);
            torch::Tensor h0;
            if (b.hidden.defined())
                h0 = b.hidden.index_select(0, ids).unsqueeze(0);
            auto out = model->actorNormalised(obs, h0);
            auto logp = torch::log_softmax(maskLogits(out.logits, masks), -1);
            auto logpA = logp.gather(-1, b.actions.index_select(0, ids).unsqueeze(-1)).squeeze(-1);
            auto ratio = torch::exp(logpA - b.logpOld.index_select(0, ids));
            auto adv = b.advantages.index_select(0, ids);
            auto surrogate = torch::min(adv * ratio, adv * torch::clamp(ratio, 1.0f - clip, 1.0f + clip));
            auto oldLogp = torch::log_softmax(b.logitsOld.index_select(0, ids), -1);
            auto kl = (oldLogp.exp() * (oldLogp - logp)).sum(-1);
            auto entropy = -(logp.exp() * logp).sum(-1);
            auto policyLoss = mean(-surrogate);
            auto meanKl = mean(kl);
            auto meanEntropy = mean(entropy);
            // Sequence q holds chunk q % c of its agent trajectory: chunk 0 starts at t = 0.
            torch::Tensor entropyTerm = entropyCoeff * meanEntropy;
            if (firstStepEntropyCoeff >= 0) {
                auto first = (ids.remainder(c) == 0).to(torch::kFloat32) * valid.select(1, 0);
                auto firstEntropy = (entropy.select(1, 0) * first).sum() / count;
                entropyTerm = entropyTerm + (firstStepEntropyCoeff - entropyCoeff) * firstEntropy;
            }
            (policyLoss + klCoeff * meanKl - entropyTerm).backward();
            if (splitActorCritic)
                valueLoss = criticFuture.get();

            const double policyValue = policyLoss.item<double>(), klValue = meanKl.item<double>(), value = valueLoss.item<double>();
            const double total = policyValue + klCoeff * klValue + learn.valueLossCoeff * value - entropyTerm.item<double>();
            if (!std::isfinite(total)) {
                stats.nonFinite = true; // no optimiser step with a non-finite loss
                return stats;
            }
            {
                torch::NoGradGuard noGrad;
                stats.policyLoss += policyValue;
                stats.valueLoss += value;
                stats.kl += klValue;
                stats.entropy += meanEntropy.item<double>();
                stats.clipFraction += mean(((ratio - 1.0f).abs() > clip).to(torch::kFloat32)).item<double>();
                ++stats.minibatches;
            }
            if (klStop > 0 && klValue > klStop) {
                stopped = true; // the policy has moved far enough this iteration: no step, no more epochs
                break;
            }
            if (learn.gradClipNorm > 0) {
                torch::nn::utils::clip_grad_norm_(actorParameters, learn.gradClipNorm);
                torch::nn::utils::clip_grad_norm_(criticParameters, learn.gradClipNorm);
            }
            optimizer->step();
            ++stats.steps;
        }
    }
    const double m = std::max(1, stats.minibatches);
    stats.policyLoss /= m;
    stats.valueLoss /= m;
    stats.kl /= m;
    stats.entropy /= m;
    stats.clipFraction /= m;
    return stats;
}

EvaluationMetrics Trainer::Private::evaluate(bool baseline)
{
    EvaluationMetrics m;
    if (baseline)
        m = evaluateGreedyBaseline(graph, settings.scenario, settings.learn.evaluationEpisodes, settings.seed);
    else {
        TrainedPolicy policy(model, false);
        m = evaluatePolicy(graph, settings.scenario, policy, settings.learn.evaluationEpisodes, evaluationSeed(settings.seed));
    }
    m.iteration = iteration;
    m.envSteps = envSteps;
    m.baseline = baseline;
    return m;
}

Trainer::Trainer(TrainerSettings settings)
    : d(std::make_unique<Private>())
{
    d->settings = std::move(settings);
    auto &s = d->settings;
    if (s.runDir.isEmpty())
        throw PatrolError(QStringLiteral("--out: a run folder is required"));

    // Resume: the checkpoint's learn config wins (except the step budget), then the checks.
    std::optional<CheckpointState> resumed;
    const QString requestedPreset = s.learn.preset;
    const QString ckpt = checkpointPath(s.runDir);
    if (s.resume) {
        if (!QFile::exists(ckpt))
            throw PatrolError(QStringLiteral("--resume %1: no checkpoint.pt in the run folder").arg(s.runDir));
        resumed = Checkpoint::readState(ckpt);
        const long long budget = s.learn.totalEnvSteps;
        s.learn = resumed->learn;
        s.learn.totalEnvSteps = std::max(budget, resumed->envSteps);
        s.seed = resumed->seed;
    }

    d->cells = CellTable::readJsonl(s.cellsPath);
    d->graph = PatrolGraph(d->cells, s.scenario.skipEdgesTowardNodeZero);
    s.scenario.validate(d->graph.zoneNodeCount());
    d->observationSize = d->graph.observationSize(s.scenario);
    d->cellsSha = QString::fromLatin1(sha256OfFile(s.cellsPath));
    d->shape.agents = s.scenario.agents;
    d->shape.observationSize = d->observationSize;
    d->shape.nodeCount = d->graph.nodeCount();
    d->shape.maxEst = d->graph.zoneNodeCount() > 0 ? d->graph.est(d->graph.zoneNodesByEstDescending().front()) : 1.0;
    d->shape.steps = s.scenario.steps;
    if (resumed)
        Checkpoint::validate(*resumed, s.scenario, d->observationSize, requestedPreset, ckpt);

    tuneForTraining(s.intraOpThreads());
    torch::manual_seed(s.seed);
    d->model = PolicyModel(s.learn, d->shape);
    d->optimizer = std::make_unique<torch::optim::Adam>(
        d->model->parameters(), torch::optim::AdamOptions(s.learn.learningRate).eps(s.learn.adamEpsilon));
    d->shuffleRng.seed(s.seed ^ 0x5eed5eedULL);
    d->klCoeff = s.learn.klInitial;
    const long long perIteration = static_cast<long long>(s.learn.episodesPerIteration) * s.scenario.steps;
    d->totalIterations = static_cast<int>((s.learn.totalEnvSteps + perIteration - 1) / perIteration);

    if (!QDir().mkpath(s.runDir) || !QFileInfo(s.runDir).isWritable())
        throw PatrolError(QStringLiteral("--out %1: run folder cannot be created or is not writable").arg(s.runDir));
    if (resumed) {
        auto st = Checkpoint::load(ckpt, d->model, d->optimizer.get());
        d->iteration = st.iteration;
        d->envSteps = st.envSteps;
        d->klCoeff = st.klCoeff;
        d->baselineDone = st.extra.value(QStringLiteral("baseline_done")).toBool();
        rngFromString(d->shuffleRng, st.shuffleRngState);
        if (st.extra.value(QStringLiteral("cells_sha256")).toString() != d->cellsSha)
            throw PatrolError(QStringLiteral("checkpoint %1: field \"cells_sha256\" differs from --cells %2 (checkpoint from another scenario)")
                                  .arg(ckpt, s.cellsPath));
        truncateJsonLines(d->metricsPath(), d->iteration);
        truncateJsonLines(d->timingPath(), d->iteration);
        // best.pt may come from after the checkpoint (an interrupted stretch that is now redone):
        // it is still a policy this run produced and evaluated, so it stays the one to beat.
        const QString best = bestCheckpointPath(s.runDir);
        if (QFile::exists(best)) {
            const auto bestState = Checkpoint::readState(best);
            d->result.bestEvaluation = EvaluationMetrics::fromJson(bestState.extra.value(QStringLiteral("evaluation")).toObject());
            d->result.bestCheckpointPath = best;
        }
    } else {
        if (QFile::exists(ckpt))
            throw PatrolError(QStringLiteral("--out %1: the folder already holds a run (use --resume, or another folder)").arg(s.runDir));
        QFile::remove(bestCheckpointPath(s.runDir)); // a stale one from a run whose checkpoint was deleted
        d->writeConfig();
        QFile::remove(d->metricsPath());
        QFile::remove(d->timingPath());
        QFile probe(d->metricsPath());
        if (!probe.open(QIODevice::WriteOnly))
            throw PatrolError(QStringLiteral("--out %1: run folder is not writable").arg(s.runDir));
    }
    d->collector = std::make_unique<RolloutCollector>(d->graph, s.scenario, s.learn.episodesPerIteration, s.seed * 1000003ULL);
}

Trainer::~Trainer() = default;

void Trainer::setRecordCallback(std::function<void(const QJsonObject &)> callback)
{
    d->callback = std::move(callback);
}

int Trainer::iteration() const { return d->iteration; }
long long Trainer::envSteps() const { return d->envSteps; }
int Trainer::totalIterations() const { return d->totalIterations; }
int Trainer::observationSize() const { return d->observationSize; }
const TrainerSettings &Trainer::settings() const { return d->settings; }

QString Trainer::checkpointPath(const QString &runDir)
{
    return runDir + QStringLiteral("/checkpoint.pt");
}

QString Trainer::bestCheckpointPath(const QString &runDir)
{
    return runDir + QStringLiteral("/best.pt");
}

QString Trainer::existingBestCheckpoint(const QString &runDir)
{
    const QString path = bestCheckpointPath(runDir);
    if (!QFile::exists(path))
        throw PatrolError(QStringLiteral("%1 has no best.pt (the run has not reached its first evaluation)").arg(runDir));
    return path;
}

bool Trainer::isBetterEvaluation(const EvaluationMetrics &candidate, const EvaluationMetrics &best)
{
    if (best.episodes == 0)
        return candidate.episodes > 0;
    const double a[] = {candidate.w3, candidate.w5, candidate.w10, candidate.w20};
    const double b[] = {best.w3, best.w5, best.w10, best.w20};
    for (int k = 0; k < 4; ++k) {
        if (a[k] != b[k])
            return a[k] > b[k];
    }
    return false;
}

TrainResult Trainer::run(Feedback *feedback)
{
    auto &s = d->settings;
    const auto &learn = s.learn;
    const QString ckpt = checkpointPath(s.runDir);
    const int evalEvery = learn.effectiveEvaluationEvery(d->totalIterations);
    const long long perIteration = static_cast<long long>(learn.episodesPerIteration) * s.scenario.steps;
    TrainResult &result = d->result;
    QElapsedTimer wall;
    wall.start();

    auto writeCheckpoint = [&] {
        Checkpoint::save(ckpt, d->state(), d->model, *d->optimizer);
        result.checkpointPath = ckpt;
    };

    if (!d->baselineDone) {
        result.baseline = d->evaluate(true);
        d->emitRecord(result.baseline.toJson());
        d->baselineDone = true;
    }
    if (feedback)
        feedback->setProgress(100.0 * d->envSteps / std::max(1LL, learn.totalEnvSteps));

    while (d->iteration < d->totalIterations) {
        if (feedback && !feedback->waitWhilePaused()) {
            result.canceled = true;
            break;
        }
        const std::string snapshot = Checkpoint::serialize(d->state(), d->model, *d->optimizer);
        QElapsedTimer timer;
        timer.start();
        const int seqLen = std::min(learn.effectiveSequenceLength(), s.scenario.steps);
        RolloutBatch batch = d->collector->collect(d->model, static_cast<int64_t>(d->iteration) * learn.episodesPerIteration, seqLen, feedback);
        if (!batch.complete) {
            result.canceled = true;
            break;
        }
        const double rolloutSeconds = timer.nsecsElapsed() / 1e9;
        const double lr = learn.learningRateAt(d->iteration, d->totalIterations);
        for (auto &group : d->optimizer->param_groups())
            static_cast<torch::optim::AdamOptions &>(group.options()).lr(lr);
        const auto prepared = d->prepare(batch);
        const double prepareSeconds = timer.nsecsElapsed() / 1e9 - rolloutSeconds;
        const double klUsed = d->klCoeff;
        const auto stats = d->update(prepared, feedback);
        const double updateSeconds = timer.nsecsElapsed() / 1e9 - rolloutSeconds - prepareSeconds;
        if (stats.canceled) {
            Checkpoint::writeAtomically(ckpt, snapshot); // the state of the last complete iteration
            result.checkpointPath = ckpt;
            result.canceled = true;
            result.iterations = d->iteration;
            result.envSteps = d->envSteps;
            return result;
        }
        if (stats.nonFinite || !allFinite(*d->model))
            throw PatrolError(QStringLiteral("training stopped at iteration %1: a loss or a parameter became NaN or Inf; "
                                             "the last good checkpoint is kept (%2)")
                                  .arg(d->iteration + 1)
                                  .arg(QFile::exists(ckpt) ? ckpt : QStringLiteral("none written yet")));
        ++d->iteration;
        d->envSteps += perIteration;
        if (stats.kl > 2.0 * learn.klTarget)
            d->klCoeff *= 1.5;
        else if (stats.kl < 0.5 * learn.klTarget)
            d->klCoeff *= 0.5;

        IterationMetrics m;
        m.iteration = d->iteration;
        m.envSteps = d->envSteps;
        m.wallSeconds = wall.elapsed() / 1000.0;
        m.envStepsPerSecond = perIteration / std::max(1e-9, rolloutSeconds + prepareSeconds + updateSeconds);
        m.rolloutSeconds = rolloutSeconds;
        m.prepareSeconds = prepareSeconds;
        m.updateSeconds = updateSeconds;
        m.rewardMean = batch.episodeRewards.mean().item<double>();
        m.rewardMin = batch.episodeRewards.min().item<double>();
        m.rewardMax = batch.episodeRewards.max().item<double>();
        m.policyLoss = stats.policyLoss;
        m.valueLoss = stats.valueLoss;
        m.entropy = stats.entropy;
        m.kl = stats.kl;
        m.klCoeff = klUsed;
        m.clipFraction = stats.clipFraction;
        m.learningRate = lr;
        m.optimizerSteps = stats.steps;
        m.entropyCoeff = learn.entropyCoeffAt(d->iteration - 1, d->totalIterations);
        appendLine(d->timingPath(), m.timingJson());
        QJsonObject full = m.toJson();
        d->emitRecord(full, true);
        if (d->callback) {
            QJsonObject timing = m.timingJson();
            timing[QStringLiteral("type")] = QStringLiteral("timing");
            d->callback(timing);
        }

        if (d->iteration % evalEvery == 0 || d->iteration == d->totalIterations) {
            result.lastEvaluation = d->evaluate(false);
            d->emitRecord(result.lastEvaluation.toJson());
            if (isBetterEvaluation(result.lastEvaluation, result.bestEvaluation)) {
                auto state = d->state();
                state.extra[QStringLiteral("evaluation")] = result.lastEvaluation.toJson();
                const QString best = bestCheckpointPath(s.runDir);
                Checkpoint::save(best, state, d->model, *d->optimizer);
                result.bestEvaluation = result.lastEvaluation;
                result.bestCheckpointPath = best;
            }
        }
        if (d->iteration % learn.checkpointEvery == 0 || d->iteration == d->totalIterations)
            writeCheckpoint();
        if (feedback)
            feedback->setProgress(100.0 * d->envSteps / std::max(1LL, learn.totalEnvSteps));
    }
    if (result.canceled || result.checkpointPath.isEmpty())
        writeCheckpoint();
    result.iterations = d->iteration;
    result.envSteps = d->envSteps;
    return result;
}

} // namespace patrol
