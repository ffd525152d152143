#pragma once

#include <QString>

namespace patrol {

// Where one run of a sweep stands (patrol sweep status):
//   Done     its DONE marker holds the manifest's config hash
//   Running  a training holds its run folder's lock now
//   Partial  a checkpoint to resume from (stopped by a signal, killed, or a preempted task)
//   Failed   its last session ended with an error (status.json "failed")
//   Missing  nothing yet, or a DONE/checkpoint of another configuration (re-planned)
enum class SweepRunState { Done, Running, Partial, Failed, Missing };
QString toString(SweepRunState state);

struct SweepRunStatus
{
    int index = 0;
    SweepRunState state = SweepRunState::Missing;
    QString message;     // a failure's message

    // What a scheduler still has to run: not done and not running now.
    bool needsRun() const { return state != SweepRunState::Done && state != SweepRunState::Running; }
};

} // namespace patrol
