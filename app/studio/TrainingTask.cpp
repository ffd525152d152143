#include "TrainingTask.h"

#include "Feedback.h"
#include "PatrolError.h"

#include <QtConcurrent/QtConcurrentRun>

namespace patrol::studio {

TrainingTask::TrainingTask(QObject *parent)
    : QObject(parent)
{
    qRegisterMetaType<patrol::TrainResult>();
    connect(&m_watcher, &QFutureWatcher<Outcome>::finished, this, [this] {
        const Outcome outcome = m_watcher.result();
        m_running = false;
        if (m_feedback)
            m_feedback->deleteLater();
        if (!outcome.error.isEmpty())
            Q_EMIT failed(outcome.error);
        else
            Q_EMIT finished(outcome.result);
    });
}

TrainingTask::~TrainingTask()
{
    // The worker reports to the Feedback and to this object: stop it and wait.
    if (m_feedback) {
        m_feedback->resume();
        m_feedback->cancel();
    }
    m_watcher.disconnect(this);
    m_watcher.waitForFinished();
}

bool TrainingTask::isPaused() const
{
    return m_feedback && m_feedback->isPaused();
}

void TrainingTask::start(const TrainerSettings &settings)
{
    if (m_running)
        return;
    m_settings = settings;
    auto *feedback = new Feedback(this);
    m_feedback = feedback;
    connect(feedback, &Feedback::progressChanged, this, &TrainingTask::progressChanged);
    m_running = true;
    QPointer<TrainingTask> self(this);
    m_watcher.setFuture(QtConcurrent::run([settings, feedback, self]() -> Outcome {
        Outcome outcome;
        try {
            tuneForTraining(settings.threads);
            Trainer trainer(settings);
            trainer.setRecordCallback([self](const QJsonObject &record) {
                // From the worker thread: queue it to the GUI thread.
                if (self)
                    QMetaObject::invokeMethod(self.data(), [self, record] {
                        if (self)
                            Q_EMIT self->recordReceived(record);
                    }, Qt::QueuedConnection);
            });
            outcome.result = trainer.run(feedback);
        } catch (const PatrolError &e) {
            outcome.error = e.message();
        } catch (const std::exception &e) {
            outcome.error = QString::fromUtf8(e.what());
        }
        return outcome;
    }));
    Q_EMIT started();
}

void TrainingTask::pause()
{
    if (m_running && m_feedback)
        m_feedback->pause();
}

void TrainingTask::resume()
{
    if (m_running && m_feedback)
        m_feedback->resume();
}

void TrainingTask::cancel()
{
    if (m_running && m_feedback) {
        m_feedback->resume(); // a paused trainer must wake up to see the cancel
        m_feedback->cancel();
    }
}

} // namespace patrol::studio
