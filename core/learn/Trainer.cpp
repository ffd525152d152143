#include "Trainer.h"

#include "CachingCpuAllocator.h"
#include "CellTable.h"
#include "Checkpoint.h"
#include "Feedback.h"
#include "Gae.h"
#include "JointObservation.h"
#include "MachineLimits.h"
#include "PatrolError.h"
#include "PolicyEvaluation.h"
#include "PolicyModel.h"
#include "PpoLoss.h"
#include "PpoUpdate.h"
#include "RolloutCollector.h"
#include "RunFolder.h"
#include "TrainedPolicy.h"
#include "env/PatrolGraph.h"

#include <QCoreApplication>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QJsonArray>
#include <QJsonDocument>
#include <QtGlobal>

#include <torch/torch.h>
#include <torch/version.h>

#include <malloc.h>
#include <unistd.h>

#include <algorithm>
#include <future>
#include <limits>
#include <optional>
#include <cmath>
#include <random>
#include <sstream>

namespace patrol {

bool TrainerSettings::splitsActorCritic() const
{
    return threads >= 2 && threadSplit == ThreadSplit::ActorCritic;
}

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
    // Large tensors: reused by the allocator's cache (glibc caps its mmap threshold at 32 MB, so
    // raising it cannot help). Small ones: glibc keeps up to 1 GB of freed heap instead of
    // trimming it back to the system after every minibatch.
    CachingCpuAllocator::installForProcess();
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


// The checkpoint to resume: checkpoint.pt, or when it is missing or damaged the one before it, then
// best.pt (a full checkpoint too). `notice` says why the first was passed over.
QString resumableCheckpoint(const RunFolder &folder, QString &notice)
{
    QStringList refused;
    for (const QString &path : {folder.checkpointPath(), folder.previousCheckpointPath(), folder.bestCheckpointPath()}) {
        if (!QFileInfo::exists(path))
            continue;
        try {
            Checkpoint::readState(path);
            if (!refused.isEmpty() || path != folder.checkpointPath())
                notice = QStringLiteral("%1; resuming from %2").arg(refused.isEmpty() ? QStringLiteral("%1: missing").arg(folder.checkpointPath()) : refused.join(QStringLiteral("; ")), path);
            return path;
        } catch (const PatrolError &e) {
            refused << e.message();
        }
    }
    if (refused.isEmpty())
        throw PatrolError(QStringLiteral("--resume %1: no checkpoint.pt in the run folder").arg(folder.path()));
    throw PatrolError(QStringLiteral("--resume %1: no usable checkpoint: %2").arg(folder.path(), refused.join(QStringLiteral("; "))));
}

// config.json and the checkpoint describe the same run: two trainings that once wrote one folder
// (or a hand edit) would otherwise resume a mixture.
void checkConfigMatches(const RunFolder &folder, const CheckpointState &state, const QString &checkpoint)
{
    if (!QFileInfo::exists(folder.configPath()))
        throw PatrolError(QStringLiteral("--resume %1: config.json is missing").arg(folder.path()));
    const QJsonObject config = folder.readConfig();
    const auto mismatch = [&](const QString &field, const QString &inConfig, const QString &inCheckpoint) {
        if (inConfig != inCheckpoint)
            throw PatrolError(QStringLiteral("%1: field \"%2\" is %3 but %4 has %5 (two runs wrote this folder?)")
                                  .arg(folder.configPath(), field, inConfig.isEmpty() ? QStringLiteral("missing") : inConfig, checkpoint, inCheckpoint));
    };
    mismatch(QStringLiteral("seed"), config.value(QLatin1String("seed")).toString(), QString::number(state.seed));
    mismatch(QStringLiteral("preset"), config.value(QLatin1String("preset")).toString(), state.learn.preset);
    mismatch(QStringLiteral("cells.sha256"), config.value(QLatin1String("cells")).toObject().value(QLatin1String("sha256")).toString(),
             state.extra.value(QStringLiteral("cells_sha256")).toString());
}

// checkpoint.pt becomes checkpoint.previous.pt (a hard link renamed into place: atomic, no copy)
// just before a new one replaces it.
void keepPreviousCheckpoint(const RunFolder &folder)
{
    const QByteArray current = folder.checkpointPath().toLocal8Bit();
    if (!QFileInfo(folder.checkpointPath()).isFile())
        return;
    const QByteArray previous = folder.previousCheckpointPath().toLocal8Bit();
    const QByteArray temporary = previous + '.' + QByteArray::number(QCoreApplication::applicationPid()) + ".tmp";
    ::unlink(temporary.constData());
    if (::link(current.constData(), temporary.constData()) != 0 || ::rename(temporary.constData(), previous.constData()) != 0)
        ::unlink(temporary.constData()); // no hard links here: the latest checkpoint alone is kept
}

bool allFinite(torch::nn::Module &m)
{
    for (const auto &p : m.parameters()) {
        if (!torch::isfinite(p).all().item<bool>())
            return false;
    }
    return true;
}


// Before any tensor is made: an estimate of what the network (weights, gradients and Adam's two
// moments) and one iteration's rollout (observations kept for the update, the actor's and the
// critic's inputs) need, refused with the size when it exceeds the machine's memory. A full
// observation (--los -1) on a city grid or layers of 200,000 units would otherwise end in a
// std::bad_alloc deep inside libtorch.
void requireTrainingMemory(const TrainerSettings &s, const ModelShape &shape)
{
    const LearnConfig &l = s.learn;
    const double d = shape.observationSize, n = shape.agents;
    double parameters = 0;
    const auto layers = [&](double in, const std::vector<int> &sizes) {
        for (int size : sizes) {
            parameters += in * size + size;
            in = size;
        }
        return in;
    };
    double actorOut = layers(d, l.encoderLayers);
    if (l.gruSize > 0) {
        parameters += 3.0 * (actorOut * l.gruSize + double(l.gruSize) * l.gruSize + 2.0 * l.gruSize);
        actorOut = l.gruSize;
    }
    parameters += actorOut * 9 + 9;
    const double criticIn = (l.algorithm == LearnAlgorithm::Mappo ? n * d : d) + 1;
    parameters += layers(criticIn, l.criticLayers) + 1;
    if (l.algorithm == LearnAlgorithm::Vdppo && l.mixer == ValueMixer::Qmix)
        parameters += n * d * (double(l.mixerEmbedding) * (n + 3));
    const double network = parameters * 4.0 * sizeof(float);
    const double observations = double(l.episodesPerIteration) * (s.scenario.steps + 1) * n * d * sizeof(float);
    const double rollout = observations * (l.algorithm == LearnAlgorithm::Ippo ? 3.0 : 4.0);
    const double needed = network + rollout;
    const double available = physicalMemoryBytes();
    if (available > 0 && needed > available)
        throw PatrolError(QStringLiteral("training would need about %1 (network %2 for %3 parameters, rollout %4 for observations of %5 values), "
                                         "more than this machine's %6 of memory: use a smaller --los (%7 now), smaller encoder_layers/"
                                         "critic_layers or fewer episodes_per_iteration")
                              .arg(gigabytes(needed), gigabytes(network))
                              .arg(parameters, 0, 'g', 3)
                              .arg(gigabytes(rollout))
                              .arg(shape.observationSize)
                              .arg(gigabytes(available))
                              .arg(s.scenario.lineOfSight));
}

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
    std::shared_ptr<RunFolderLock> lock;
    bool baselineDone = false;
    std::function<void(const QJsonObject &)> callback;
    QString cellsSha;
    QString resumedFrom;
    QString resumeNotice;
    TrainResult result;

    RunFolder folder() const { return RunFolder(settings.runDir); }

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
            folder().appendMetrics(o);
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
        if (!settings.zoneName.isEmpty())
            o[QStringLiteral("zone")] = settings.zoneName;
        folder().writeConfig(o, settings.folderLabel);
    }

    PpoUpdate ppo() { return PpoUpdate(settings, shape, observationSize, model, *optimizer, shuffleRng); }
    EvaluationMetrics evaluate(bool baseline);
};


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
        throw PatrolError(QStringLiteral("%1: a run folder is required").arg(s.folderLabel));

    // Resume: the checkpoint's learn config wins (except the step budget), then the checks.
    std::optional<CheckpointState> resumed;
    const QString requestedPreset = s.learn.preset;
    const QString ckpt = checkpointPath(s.runDir);
    if (s.resume) {
        d->resumedFrom = resumableCheckpoint(RunFolder(s.runDir), d->resumeNotice);
        resumed = Checkpoint::readState(d->resumedFrom);
        checkConfigMatches(RunFolder(s.runDir), *resumed, d->resumedFrom);
        const long long budget = s.budgetGiven ? s.learn.totalEnvSteps : resumed->learn.totalEnvSteps;
        s.learn = resumed->learn;
        s.learn.totalEnvSteps = std::max(budget, resumed->envSteps);
        s.seed = resumed->seed;
    }

    s.learn.validate();
    d->cells = CellTable::readJsonl(s.cellsPath);
    d->graph = PatrolGraph(d->cells, s.scenario.skipEdgesTowardNodeZero);
    s.scenario.validate(d->graph.zoneNodeCount());
    d->observationSize = d->graph.observationSize(s.scenario);
    d->cellsSha = CellTable::contentSha256(s.cellsPath);
    d->shape.agents = s.scenario.agents;
    d->shape.observationSize = d->observationSize;
    d->shape.nodeCount = d->graph.nodeCount();
    d->shape.maxEst = d->graph.zoneNodeCount() > 0 ? d->graph.est(d->graph.zoneNodesByEstDescending().front()) : 1.0;
    d->shape.steps = s.scenario.steps;
    if (resumed)
        Checkpoint::validate(*resumed, s.scenario, d->observationSize, requestedPreset, d->resumedFrom);

    requireTrainingMemory(s, d->shape);

    tuneForTraining(s.intraOpThreads());
    torch::manual_seed(s.seed);
    d->model = PolicyModel(s.learn, d->shape);
    d->optimizer = std::make_unique<torch::optim::Adam>(
        d->model->parameters(), torch::optim::AdamOptions(s.learn.learningRate).eps(s.learn.adamEpsilon));
    d->shuffleRng.seed(s.seed ^ 0x5eed5eedULL);
    d->klCoeff = s.learn.klInitial;
    const long long perIteration = static_cast<long long>(s.learn.episodesPerIteration) * s.scenario.steps;
    const long long iterations = s.learn.totalEnvSteps / perIteration + (s.learn.totalEnvSteps % perIteration != 0);
    if (iterations > std::numeric_limits<int>::max())
        throw PatrolError(QStringLiteral("--env-steps %1: %2 iterations of %3 env steps, more than %4")
                              .arg(s.learn.totalEnvSteps)
                              .arg(iterations)
                              .arg(perIteration)
                              .arg(std::numeric_limits<int>::max()));
    d->totalIterations = static_cast<int>(iterations);

    if (!QDir().mkpath(s.runDir) || !QFileInfo(s.runDir).isWritable())
        throw PatrolError(QStringLiteral("%1 %2: run folder cannot be created or is not writable").arg(s.folderLabel, s.runDir));
    // Before anything in the folder changes: one training per run folder, then what a killed
    // writer of an earlier session left (nothing else can be writing it now).
    d->lock = RunFolderLock::acquire(s.runDir, s.folderLabel);
    d->folder().removeStaleTemporaries();
    if (resumed) {
        auto st = Checkpoint::load(d->resumedFrom, d->model, d->optimizer.get());
        d->iteration = st.iteration;
        d->envSteps = st.envSteps;
        d->klCoeff = st.klCoeff;
        d->baselineDone = st.extra.value(QStringLiteral("baseline_done")).toBool();
        rngFromString(d->shuffleRng, st.shuffleRngState);
        if (st.extra.value(QStringLiteral("cells_sha256")).toString() != d->cellsSha)
            throw PatrolError(QStringLiteral("checkpoint %1: field \"cells_sha256\" differs from --cells %2 (checkpoint from another scenario)")
                                  .arg(d->resumedFrom, s.cellsPath));
        d->folder().truncateRecords(d->iteration);
        // best.pt may come from after the checkpoint (an interrupted stretch that is now redone):
        // it is still a policy this run produced and evaluated, so it stays the one to beat.
        const QString best = bestCheckpointPath(s.runDir);
        if (QFile::exists(best)) {
            const auto bestState = Checkpoint::readState(best);
            d->result.bestEvaluation = EvaluationMetrics::fromJson(bestState.extra.value(QStringLiteral("evaluation")).toObject());
            d->result.bestCheckpointPath = best;
        }
    } else {
        // best.pt alone (a run killed before its first checkpoint) is a run too: --resume takes it.
        for (const QString &held : {ckpt, d->folder().previousCheckpointPath(), bestCheckpointPath(s.runDir)})
            if (QFile::exists(held))
                throw PatrolError(QStringLiteral("%1 %2: the folder already holds a run (%3; resume it, or use another folder)")
                                      .arg(s.folderLabel, s.runDir, QFileInfo(held).fileName()));
        d->writeConfig();
        d->folder().clearRecords();
        QFile probe(d->folder().metricsPath());
        if (!probe.open(QIODevice::WriteOnly))
            throw PatrolError(QStringLiteral("%1 %2: run folder is not writable").arg(s.folderLabel, s.runDir));
    }
    d->collector = std::make_unique<RolloutCollector>(d->graph, s.scenario, s.learn.episodesPerIteration, s.seed * 1000003ULL);
}

Trainer::~Trainer() = default;

std::shared_ptr<RunFolderLock> Trainer::runLock() const
{
    return d->lock;
}

QString Trainer::cellsSha256(const QString &cellsPath)
{
    return CellTable::contentSha256(cellsPath);
}

void Trainer::setRecordCallback(std::function<void(const QJsonObject &)> callback)
{
    d->callback = std::move(callback);
}

int Trainer::iteration() const { return d->iteration; }
QString Trainer::resumedFrom() const { return d->resumedFrom; }
QString Trainer::resumeNotice() const { return d->resumeNotice; }
long long Trainer::envSteps() const { return d->envSteps; }
int Trainer::totalIterations() const { return d->totalIterations; }
int Trainer::observationSize() const { return d->observationSize; }
const TrainerSettings &Trainer::settings() const { return d->settings; }
const PolicyModel &Trainer::model() const { return d->model; }

QString Trainer::checkpointPath(const QString &runDir)
{
    return RunFolder(runDir).checkpointPath();
}

QString Trainer::bestCheckpointPath(const QString &runDir)
{
    return RunFolder(runDir).bestCheckpointPath();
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
    // The cached tensor blocks serve this run's minibatches; afterwards the memory goes back.
    struct ReleaseTensorCache
    {
        ~ReleaseTensorCache() { CachingCpuAllocator::releaseProcessCache(); }
    } releaseTensorCache;

    auto writeCheckpoint = [&] {
        keepPreviousCheckpoint(d->folder());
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
        d->collector->setExploringStarts(learn.exploringStartsAt(d->iteration, d->totalIterations));
        RolloutBatch batch = d->collector->collect(d->model, static_cast<int64_t>(d->iteration) * learn.episodesPerIteration, seqLen, feedback);
        if (!batch.complete) {
            result.canceled = true;
            break;
        }
        const double rolloutSeconds = timer.nsecsElapsed() / 1e9;
        const double lr = learn.learningRateAt(d->iteration, d->totalIterations);
        for (auto &group : d->optimizer->param_groups())
            static_cast<torch::optim::AdamOptions &>(group.options()).lr(lr);
        const auto prepared = d->ppo().prepare(batch);
        const double prepareSeconds = timer.nsecsElapsed() / 1e9 - rolloutSeconds;
        const double klUsed = d->klCoeff;
        const auto stats = d->ppo().update(prepared, d->iteration, d->totalIterations, d->klCoeff, feedback);
        const double updateSeconds = timer.nsecsElapsed() / 1e9 - rolloutSeconds - prepareSeconds;
        if (stats.canceled) {
            keepPreviousCheckpoint(d->folder());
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
        d->klCoeff = adaptKlCoefficient(d->klCoeff, stats.kl, learn.klTarget);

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
        d->folder().appendTiming(m.timingJson());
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
        // The first iteration is checkpointed at once: a run killed before checkpointEvery
        // iterations still has something to resume.
        if (d->iteration == 1 || d->iteration % learn.checkpointEvery == 0 || d->iteration == d->totalIterations)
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
