#pragma once

#include "Feedback.h"
#include "PatrolError.h"

#include <QFutureWatcher>
#include <QObject>
#include <QPointer>
#include <QString>
#include <QtConcurrent/QtConcurrentRun>

#include <exception>
#include <functional>
#include <optional>

namespace patrol::studio {

// The studio's long work, after QGIS's QgsTask: the work runs on a worker thread (QtConcurrent),
// its result is handed over on the GUI thread, progress and cancellation go through a Feedback,
// and every exception becomes the text of failed(). Starting a job while one runs cancels the
// running one and discards its result. The destructor cancels every job still running and waits
// for it, so no job outlives its Feedback or the objects its result is handed to.
class StudioTaskBase : public QObject
{
    Q_OBJECT
public:
    explicit StudioTaskBase(QObject *parent = nullptr);
    ~StudioTaskBase() override;

    bool isRunning() const { return m_running; }
    // The running job's Feedback, or null.
    Feedback *feedback() const { return m_running ? m_feedback.data() : nullptr; }
    // Cancels every job and waits for it to end, dropping its result. The destructor does this;
    // an owner whose result handlers use the owner's members calls it in its own destructor.
    void cancelAndWait();

    // A job whose work returns normally after a cancel (a trainer that stops at an iteration
    // boundary and says so in its result) hands that result over instead of canceled().
    void setCancelYieldsResult(bool yields) { m_cancelYieldsResult = yields; }
    bool cancelYieldsResult() const { return m_cancelYieldsResult; }

public Q_SLOTS:
    void cancel();
    void pause();
    void resume();

Q_SIGNALS:
    void started();
    void progressChanged(double percent);
    void failed(const QString &message);
    void canceled();

protected:
    // Cancels the running job and makes the new job's Feedback (a child of this object).
    Feedback *beginJob(QObject *watcher);
    // The job of `watcher` has ended: false for a job superseded by a newer one (its result is dropped).
    bool endJob(QObject *watcher, Feedback *feedback);
private:
    QPointer<Feedback> m_feedback;
    QObject *m_current = nullptr;
    bool m_running = false;
    bool m_cancelYieldsResult = false;
};

template <typename T>
class StudioTask : public StudioTaskBase
{
public:
    using StudioTaskBase::StudioTaskBase;
    using Work = std::function<T(Feedback *feedback)>;
    using Done = std::function<void(T result)>;

    // Runs `work` on a worker thread; `done` gets its result on the GUI thread unless the job was
    // canceled (canceled()), failed (failed()) or superseded by a newer startJob().
    void startJob(Work work, Done done)
    {
        auto *watcher = new QFutureWatcher<Outcome>(this);
        Feedback *feedback = beginJob(watcher);
        connect(watcher, &QFutureWatcherBase::finished, this, [this, watcher, feedback, done = std::move(done)] {
            Outcome outcome = watcher->result();
            if (!endJob(watcher, feedback))
                return;
            if (outcome.canceled && !(cancelYieldsResult() && outcome.value))
                Q_EMIT canceled();
            else if (!outcome.value)
                Q_EMIT failed(outcome.error);
            else
                done(std::move(*outcome.value));
        });
        watcher->setFuture(QtConcurrent::run([work = std::move(work), feedback]() -> Outcome {
            Outcome outcome;
            try {
                outcome.value.emplace(work(feedback));
            } catch (const PatrolError &e) {
                outcome.error = e.message();
            } catch (const std::exception &e) {
                outcome.error = QString::fromUtf8(e.what());
            } catch (...) {
                outcome.error = QStringLiteral("unknown error");
            }
            outcome.canceled = feedback->isCanceled();
            return outcome;
        }));
        Q_EMIT started();
    }

private:
    struct Outcome
    {
        std::optional<T> value;
        QString error;
        bool canceled = false;
    };
};

} // namespace patrol::studio
