#pragma once

#include <atomic>
#include <initializer_list>
#include <thread>
#include <vector>

namespace patrol {
class Feedback;
}

namespace patrol::cli {

// While it lives, the given signals cancel `feedback` (from a watcher thread: a signal handler
// may only set a flag), so that a training stops at its last complete iteration with a
// checkpoint. The first caught signal restores the default handlers: a second one kills at once.
// One at a time per process.
class StopSignals
{
public:
    StopSignals(std::initializer_list<int> signals, Feedback &feedback);
    ~StopSignals();
    StopSignals(const StopSignals &) = delete;
    StopSignals &operator=(const StopSignals &) = delete;

    // The signal that stopped the run (SIGINT, SIGTERM, SIGUSR1, ...); 0 when none came.
    int caught() const;
    // Restores the default handlers and stops the watcher (the destructor does it too).
    void release();

private:
    std::vector<int> m_signals;
    std::atomic<bool> m_finished{false};
    std::thread m_watcher;
    bool m_released = false;
};

} // namespace patrol::cli
