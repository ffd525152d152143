#pragma once

#include <QJsonObject>
#include <QString>

namespace patrol {

// Which checkpoint of a trained run: checkpoint.pt (the latest) or best.pt (the run's best
// periodic evaluation).
enum class RunCheckpoint { Latest, Best };

// The policy a user picks, before it is loaded for a scenario: the greedy baseline, uniformly
// random valid moves, or a trained run folder with one of its checkpoints.
struct PolicySpec
{
    enum class Kind { Greedy, Random, Trained };

    Kind kind = Kind::Greedy;
    QString runDir;                               // Trained
    QString checkpoint;                           // Trained: this file instead of the run's own
    RunCheckpoint which = RunCheckpoint::Latest;  // Trained, when checkpoint is empty
    bool argmax = false;                          // Trained: the most probable action, not a sample

    static PolicySpec greedy();
    static PolicySpec random();
    static PolicySpec trained(const QString &runDir, RunCheckpoint which = RunCheckpoint::Latest, bool argmax = false);

    QJsonObject toJson() const;
};

} // namespace patrol
