#include "StopSignals.h"

#include "Feedback.h"

#include <chrono>
#include <csignal>

namespace patrol::cli {

namespace {

std::atomic<int> g_caught{0};
std::vector<int> g_handled;

extern "C" void onStopSignal(int signal)
{
    int expected = 0;
    g_caught.compare_exchange_strong(expected, signal);
    for (int sig : g_handled)
        std::signal(sig, SIG_DFL); // a second signal kills at once
}

} // namespace

StopSignals::StopSignals(std::initializer_list<int> signals, Feedback &feedback)
    : m_signals(signals)
{
    g_caught.store(0);
    g_handled = m_signals;
    for (int sig : m_signals)
        std::signal(sig, onStopSignal);
    m_watcher = std::thread([this, &feedback] {
        while (!m_finished.load()) {
            if (g_caught.load() != 0) {
                feedback.cancel();
                return;
            }
            std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
    });
}

StopSignals::~StopSignals()
{
    release();
}

int StopSignals::caught() const
{
    return g_caught.load();
}

void StopSignals::release()
{
    if (m_released)
        return;
    m_released = true;
    m_finished.store(true);
    if (m_watcher.joinable())
        m_watcher.join();
    for (int sig : m_signals)
        std::signal(sig, SIG_DFL);
}

} // namespace patrol::cli
