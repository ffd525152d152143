#pragma once

#include "LearnConfig.h"
#include "TrainingRecords.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>
#include <QString>

#include <functional>
#include <memory>

namespace patrol {

class Feedback;
class PolicyModel;
class RunFolderLock;

// How --threads T >= 2 is used (docs/training.md, "Threads"):
//   ActorCritic: every minibatch back-propagates the actor loss on the calling thread and the
//                critic/mixer loss on a second one (they share no parameters), each with T/2
//                intra-op threads; the results do not depend on T.
//   IntraOp:     one thread of control, libtorch's intra-op parallelism at T threads.
enum class ThreadSplit { ActorCritic, IntraOp };
QString toString(ThreadSplit split);
ThreadSplit threadSplitFromString(const QString &text, const QString &field = QStringLiteral("--thread-split"));

// What to train, where.
struct TrainerSettings
{
    QString cellsPath;               // cells.jsonl
    ScenarioConfig scenario;
    LearnConfig learn;
    QString runDir;                  // metrics, config.json and checkpoints go here
    unsigned long long seed = 1;
    int threads = 1;                 // threads of the update (see ThreadSplit; the environment is single-threaded)
    ThreadSplit threadSplit = ThreadSplit::ActorCritic;
    bool resume = false;             // continue from runDir/checkpoint.pt
    // learn.totalEnvSteps was asked for (patrol train --env-steps): a resume trains to it. Without
    // it a resume keeps the run's own budget (the checkpoint's), not a preset's default.
    bool budgetGiven = false;
    // The patrol zone the cells were built for, recorded in config.json as "zone" (the studio's
    // zone name, so that its Runs dock can say which zone a run patrols); empty: not recorded.
    QString zoneName;
    // How errors name the run folder: "--out" for patrol train, "run folder" in the studio.
    QString folderLabel = QStringLiteral("--out");

    // Whether the update back-propagates the actor and critic sides on two threads at once.
    bool splitsActorCritic() const;
    // libtorch intra-op threads for `threads` and `threadSplit` (per side when split).
    int intraOpThreads() const;
};

struct TrainResult
{
    int iterations = 0;
    long long envSteps = 0;
    bool canceled = false;
    QString checkpointPath;          // the last checkpoint written
    EvaluationMetrics lastEvaluation;
    EvaluationMetrics bestEvaluation; // the best periodic evaluation so far (episodes 0: none yet)
    QString bestCheckpointPath;      // best.pt, the weights of bestEvaluation
    EvaluationMetrics baseline;
};

// Runs VDPPO / IPPO / MAPPO (model-spec §7) on one scenario, writing into the run folder:
//   config.json     scenario, preset, learn config, seed, threads, versions, sha256 of cells.jsonl
//   metrics.jsonl   one line per iteration and per evaluation (deterministic for seed + threads)
//   timing.jsonl    wall time and env-steps/s per iteration (not deterministic)
//   checkpoint.pt   the latest checkpoint (after the first iteration, every checkpointEvery
//                   iterations, at the end and on cancel)
//   checkpoint.previous.pt  the one before it, kept for --resume when the latest is damaged
//   best.pt         a checkpoint of the best periodic evaluation (W3, then W5, W10, W20), written
//                   when an evaluation beats it: PPO can leave a good policy late in a run
// Feedback: cancel (a checkpoint of the last complete iteration is written), pause/resume between
// iterations, progress = env steps / total. Records also go to the callback (GUI thread: queue it).
class Trainer
{
public:
    // Reads the cells and (with settings.resume) the checkpoint; throws PatrolError on bad input,
    // an unwritable run folder, or a checkpoint that does not match the scenario.
    explicit Trainer(TrainerSettings settings);
    ~Trainer();

    void setRecordCallback(std::function<void(const QJsonObject &record)> callback);

    TrainResult run(Feedback *feedback = nullptr);

    int iteration() const;
    long long envSteps() const;
    int totalIterations() const;
    int observationSize() const; // D of the scenario on these cells
    const TrainerSettings &settings() const;
    // The networks being trained (what the next checkpoint will hold).
    const PolicyModel &model() const;
    // With settings.resume: the checkpoint resumed from, and why it is not checkpoint.pt (empty
    // when it is): a damaged checkpoint.pt falls back to checkpoint.previous.pt, then best.pt.
    QString resumedFrom() const;
    QString resumeNotice() const;
    // The run folder's lock, held from the constructor on: a caller that writes to the folder
    // after the trainer is gone (status.json) keeps it as long as it needs.
    std::shared_ptr<RunFolderLock> runLock() const;

    static QString checkpointPath(const QString &runDir);
    // The hex SHA-256 of a cells file, as a checkpoint's extra "cells_sha256" holds it. Throws
    // PatrolError naming the file when it cannot be read.
    static QString cellsSha256(const QString &cellsPath);
    static QString bestCheckpointPath(const QString &runDir);
    // runDir/best.pt; throws PatrolError naming the folder when the run has none yet.
    static QString existingBestCheckpoint(const QString &runDir);
    // True when `candidate` beats `best`: higher W3, ties broken by W5, W10, W20; `best` with no
    // episodes is beaten by any evaluation.
    static bool isBetterEvaluation(const EvaluationMetrics &candidate, const EvaluationMetrics &best);

private:
    struct Private;
    std::unique_ptr<Private> d;
};

// Sets at::set_num_threads and glibc malloc thresholds (M_MMAP_THRESHOLD 256 MiB,
// M_TRIM_THRESHOLD 1 GiB): without them large freed tensors go back to the kernel and updates
// run 3.7–5× slower. OPENBLAS_CORETYPE is left alone.
void tuneForTraining(int threads);

} // namespace patrol
