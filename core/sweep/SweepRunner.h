#pragma once

#include "learn/Trainer.h"

#include <QJsonObject>
#include <QString>

#include <functional>

namespace patrol {

class Feedback;
class SweepFolder;

// What one run of a sweep did.
enum class SweepRunOutcome {
    Skipped,     // its DONE marker holds its config hash: nothing to do
    Finished,    // trained its whole budget; DONE written
    Interrupted  // canceled (a stop signal): checkpoint.pt written, resumable
};
QString toString(SweepRunOutcome outcome);

struct SweepRunReport
{
    SweepRunOutcome outcome = SweepRunOutcome::Skipped;
    bool resumed = false;       // went on from the run's checkpoint
    int startIteration = 0;
    TrainResult result;
};

// Trains one entry of a sweep into runs/NNNN with the same code `patrol train` runs (the flags
// through trainerSettingsFromArguments, a Trainer, status.json through RunFolder sessions):
//   DONE with the entry's hash           skipped
//   a checkpoint of the same entry       resumed (--resume, the entry's own budget)
//   files of another configuration       removed, trained afresh
// `threads` goes to --threads (the actor-critic split: the metrics do not depend on it).
// `feedback` cancels (a checkpoint of the last complete iteration is written). Throws
// PatrolError for bad input or a failed training (status.json then says "failed").
class SweepRunner
{
public:
    struct Options
    {
        int threads = 1;
        Feedback *feedback = nullptr;
        std::function<void(const QJsonObject &record)> recordCallback;
        // Called once the trainer is built, before training (the CLI prints its header line).
        std::function<void(const Trainer &trainer, bool resumed)> started;
    };

    static SweepRunReport runOne(const SweepFolder &sweep, int index, const Options &options);
};

} // namespace patrol
