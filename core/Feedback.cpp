#include "Feedback.h"

#include <algorithm>
#include <thread>

namespace patrol {

Feedback::Feedback(QObject *parent)
    : QObject(parent)
{
    m_sinceEmit.start();
}

bool Feedback::waitWhilePaused() const
{
    while (isPaused() && !isCanceled())
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    return !isCanceled();
}

std::unique_ptr<Feedback> Feedback::child(double from, double to)
{
    auto child = std::make_unique<Feedback>();
    child->m_parent = this;
    child->m_from = from;
    child->m_to = to;
    child->m_intervalMs = m_intervalMs;
    return child;
}

void Feedback::setProgress(double percent)
{
    percent = std::clamp(percent, 0.0, 100.0);
    if (m_parent)
        m_parent->setProgress(m_from + (m_to - m_from) * percent / 100.0);
    m_progress.store(percent, std::memory_order_relaxed);
    std::function<void(double)> callback;
    {
        std::lock_guard lock(m_mutex);
        const bool edge = (percent == 0.0 || percent == 100.0) && percent != m_lastEmitted;
        if (!edge && m_sinceEmit.elapsed() < m_intervalMs)
            return;
        m_sinceEmit.restart();
        m_lastEmitted = percent;
        callback = m_callback;
    }
    if (callback)
        callback(percent);
    Q_EMIT progressChanged(percent);
}

void Feedback::setProgressCallback(std::function<void(double)> callback)
{
    std::lock_guard lock(m_mutex);
    m_callback = std::move(callback);
}

void Feedback::cancel()
{
    if (!m_canceled.exchange(true))
        Q_EMIT canceled();
}

void Feedback::pause()
{
    m_paused.store(true);
}

void Feedback::resume()
{
    m_paused.store(false);
}

} // namespace patrol
