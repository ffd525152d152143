#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <atomic>
#include <functional>
#include <memory>
#include <mutex>

namespace patrol {

// Progress and cancellation for long work, after QGIS's QgsFeedback. Any thread may call cancel(),
// pause() or setProgress(); progressChanged is emitted at most every progressIntervalMs (and always
// for 0 and 100), so a tight loop can report freely.
class Feedback : public QObject
{
    Q_OBJECT
public:
    explicit Feedback(QObject *parent = nullptr);

    // A child's state includes its parent's: cancelling or pausing the parent stops the child too.
    bool isCanceled() const { return m_canceled.load(std::memory_order_relaxed) || (m_parent && m_parent->isCanceled()); }
    bool isPaused() const { return m_paused.load(std::memory_order_relaxed) || (m_parent && m_parent->isPaused()); }

    // Blocks while paused; returns false when canceled (while paused or before).
    bool waitWhilePaused() const;

    // Progress in percent, 0..100.
    void setProgress(double percent);
    double progress() const { return m_progress.load(std::memory_order_relaxed); }

    // Optional plain callback (the CLI's progress bar); called with the same throttling.
    void setProgressCallback(std::function<void(double)> callback);

    void setProgressIntervalMs(int ms) { m_intervalMs = ms; }

    // One stage of staged work: the child's 0..100 % is this feedback's from..to %. Cancelling or
    // pausing this feedback reaches the child; the child's own cancel stays with the child. The
    // child must not outlive this feedback.
    std::unique_ptr<Feedback> child(double from, double to);

public Q_SLOTS:
    void cancel();
    void pause();
    void resume();

Q_SIGNALS:
    void progressChanged(double percent);
    void canceled();

private:
    std::atomic<bool> m_canceled{false};
    std::atomic<bool> m_paused{false};
    std::atomic<double> m_progress{0.0};
    int m_intervalMs = 100;
    mutable std::mutex m_mutex;
    QElapsedTimer m_sinceEmit;
    double m_lastEmitted = -1.0;
    std::function<void(double)> m_callback;
    Feedback *m_parent = nullptr;
    double m_from = 0.0;
    double m_to = 100.0;
};

// Cheap helper for loops: check cancellation every `stride` iterations.
inline bool canceled(const Feedback *feedback)
{
    return feedback && feedback->isCanceled();
}

} // namespace patrol
