#pragma once

#include "LearnConfig.h"
#include "ModelShape.h"
#include "env/ScenarioConfig.h"

#include <QJsonObject>
#include <QString>

#include <string>

namespace torch::optim {
class Adam;
}

namespace patrol {

class PolicyModel;

// Everything of a run besides the tensors: where it stands, what it was trained on, RNG state.
struct CheckpointState
{
    int iteration = 0;        // completed iterations
    long long envSteps = 0;   // completed env steps
    double klCoeff = 0.3;     // κ after the last completed iteration
    ScenarioConfig scenario;
    LearnConfig learn;
    ModelShape shape;
    unsigned long long seed = 1;
    QString shuffleRngState;  // std::mt19937_64 text state (minibatch order)
    QJsonObject extra;        // free-form (e.g. the cells sha256)
    QString notice;           // set on load, not stored: why the file was read with fewer checks


    QJsonObject toJson() const;
    static CheckpointState fromJson(const QJsonObject &json, const QString &path);
};

// Checkpoint files (model-spec §7.9 "checkpoints"): a libtorch tensor archive holding the model's
// parameters and buffers and the Adam state (each an archive of its own, stored as bytes), a "meta"
// tensor of UTF-8 JSON (CheckpointState) and a "sha256" over those three, checked on every read.
// Only tensors and JSON are read back; no code. Files are written to a temporary name and renamed.
// Reading refuses, naming the file: a non-regular file (FIFO, device) before opening it, a hash
// mismatch, an iteration beyond the run's budget, and (load) NaN, Inf or absurdly large weights.
// Version 1 files (no hash) still load, with CheckpointState::notice set.
class Checkpoint
{
public:
    // Serialises to bytes (a snapshot that can be written later).
    static std::string serialize(const CheckpointState &state, PolicyModel &model, torch::optim::Adam &optimizer);
    // Writes bytes to path atomically (a temporary file, fsync, then rename). Throws PatrolError naming the file.
    static void writeAtomically(const QString &path, const std::string &bytes);
    static void save(const QString &path, const CheckpointState &state, PolicyModel &model, torch::optim::Adam &optimizer);

    // Reads only the meta part; throws PatrolError for an unreadable or foreign file.
    static CheckpointState readState(const QString &path);
    // Reads meta, then loads the tensors into model (and optimizer when not null); the model must
    // have been built for state.learn / state.shape.
    static CheckpointState load(const QString &path, PolicyModel &model, torch::optim::Adam *optimizer);

    // Throws PatrolError naming the checkpoint and the first field that does not match the
    // scenario the caller runs: N, L, D, T or the preset.
    static void validate(const CheckpointState &state, const ScenarioConfig &scenario, int observationSize,
                         const QString &preset, const QString &path);
};

} // namespace patrol
