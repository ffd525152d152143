#pragma once

#include "LearnConfig.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>
#include <QString>
#include <QVector>

#include <optional>

namespace patrol {

class RunFolder;

// Where a training run stands (the Runs dock's "status" column).
//   running      the studio that shows it is training it now
//   finished     the metrics reached the budget (learn.total_env_steps)
//   canceled     stopped by the user (Cancel); resumable from checkpoint.pt
//   interrupted  stopped without a Cancel: the studio was closed or crashed mid-run, or a CLI run
//                was killed (a "running" marker nobody is training, or no marker and short of the
//                budget); resumable from checkpoint.pt
//   failed       the trainer stopped with an error (NaN loss, unwritable folder), marker message
enum class RunStatus { Running, Finished, Canceled, Interrupted, Failed };
QString runStatusName(RunStatus status); // "running", "finished", ...
// Throws PatrolError "<context>: expected running, finished, canceled, interrupted or failed".
RunStatus runStatusFromName(const QString &name, const QString &context);

// RUN_DIR/status.json, written atomically by whoever runs the trainer (the studio's TrainingTask, patrol train):
//   {"status": "running", "updated": ISO time, "message": "...", "segments": [0, 3]}
// segments: the iteration each training session started from (0, then the checkpoint's iteration
// for every resume); timing.jsonl's wall_s restarts at each of them.
struct RunStatusMarker
{
    RunStatus status = RunStatus::Running;
    QString message;
    QString updated;
    QVector<int> segments;

    QJsonObject toJson() const;
    // Throws PatrolError naming the file and the field.
    static RunStatusMarker fromJson(const QJsonObject &object, const QString &file);
    // Read and written by RunFolder (readStatus, writeStatus).
};

// What one run folder of the trainer holds (core/learn/Trainer.h): config.json, metrics.jsonl,
// timing.jsonl, checkpoint.pt and the status marker, read without libtorch.
struct RunSummary
{
    QString runDir;
    QString name;                    // the folder's name (its start time)
    // config.json
    ScenarioConfig scenario;
    LearnConfig learn;               // learn.algorithm, learn.preset, learn.totalEnvSteps (budget)
    unsigned long long seed = 1;
    int threads = 1;
    int observationSize = 0;
    QString cellsSha256;
    QString cellsPath;               // where the cells file was when training started
    QString zoneName;                // "zone" when the studio trained it; empty for a patrol train run
    // metrics.jsonl
    int iterations = 0;              // last iteration record
    long long envSteps = 0;          // its env steps
    int evaluations = 0;
    std::optional<double> bestW3;    // max W3 over the evaluation records
    long long bestW3EnvSteps = 0;
    std::optional<double> lastW3;
    std::optional<double> greedyW3;  // the baseline record
    // timing.jsonl: wall time summed over the training sessions (see RunStatusMarker::segments)
    double durationSeconds = 0.0;
    bool hasCheckpoint = false;
    RunStatus status = RunStatus::Interrupted;
    QString message;                 // the marker's message (why it failed)

    QString algorithmName() const;   // "VDPPO", "IPPO", "MAPPO"
    // Canceled or interrupted with a checkpoint to continue from.
    bool isResumable() const;

    // Reads the folder; `live`: the caller is training this run now (a "running" marker is then
    // believed, otherwise it reads as interrupted). Throws PatrolError naming the file, the line
    // and the field for a missing or unreadable config.json, or a corrupt metrics/timing line.
    static RunSummary read(const QString &runDir, bool live = false);
    // Wall time of timing.jsonl: the sum over sessions of the last wall_s of each. Sessions start
    // at the iterations `segments` (status.json); without them, where wall_s goes down.
    static double duration(const RunFolder &folder, const QVector<int> &segments);
};

} // namespace patrol
