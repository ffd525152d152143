#include "TrainingTask.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "learn/RunSummary.h"

#include <QFile>
#include <QJsonDocument>

#include <QtConcurrent/QtConcurrentRun>

namespace patrol::studio {

namespace {

// The records of a run folder as the trainer emitted them (metrics.jsonl, then timing.jsonl as
// "timing" records): what a resumed run has behind it.
QList<QJsonObject> recordsOf(const QString &runDir)
{
    QList<QJsonObject> records;
    for (const char *name : {"metrics.jsonl", "timing.jsonl"}) {
        QFile file(runDir + QLatin1Char('/') + QLatin1String(name));
        if (!file.open(QIODevice::ReadOnly))
            continue;
        const bool timing = QLatin1String(name) == QLatin1String("timing.jsonl");
        while (!file.atEnd()) {
            const QByteArray line = file.readLine().trimmed();
            if (line.isEmpty())
                continue;
            QJsonObject record = QJsonDocument::fromJson(line).object();
            if (timing)
                record[QStringLiteral("type")] = QStringLiteral("timing");
            records << record;
        }
    }
    return records;
}

} // namespace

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
    // A run stopped this way (the studio closes) is "interrupted", not "canceled": resumable.
    *m_shuttingDown = true;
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
    const std::shared_ptr<std::atomic<bool>> shuttingDown = m_shuttingDown;
    m_watcher.setFuture(QtConcurrent::run([settings, feedback, self, shuttingDown]() -> Outcome {
        Outcome outcome;
        // From the worker thread: queue it to the GUI thread.
        const auto post = [self](const QJsonObject &record) {
            if (self)
                QMetaObject::invokeMethod(self.data(), [self, record] {
                    if (self)
                        Q_EMIT self->recordReceived(record);
                }, Qt::QueuedConnection);
        };
        std::optional<RunStatusMarker> marker;
        try {
            tuneForTraining(settings.threads);
            Trainer trainer(settings);
            // A resumed run: what it has behind it (the trainer kept the records up to its
            // checkpoint), ahead of the new records, so the curves continue.
            if (settings.resume)
                for (const QJsonObject &record : recordsOf(settings.runDir))
                    post(record);
            trainer.setRecordCallback(post);
            // status.json: running, from which iteration (see RunSummary).
            marker = RunStatusMarker::read(settings.runDir).value_or(RunStatusMarker());
            marker->status = RunStatus::Running;
            marker->message.clear();
            marker->segments << trainer.iteration();
            marker->write(settings.runDir);
            outcome.result = trainer.run(feedback);
            marker->status = !outcome.result.canceled ? RunStatus::Finished : *shuttingDown ? RunStatus::Interrupted : RunStatus::Canceled;
        } catch (const PatrolError &e) {
            outcome.error = e.message();
        } catch (const std::exception &e) {
            outcome.error = QString::fromUtf8(e.what());
        }
        // A trainer that could not start (bad settings, a checkpoint of another scenario) leaves
        // the run's status as it was.
        if (marker) {
            if (!outcome.error.isEmpty()) {
                marker->status = RunStatus::Failed;
                marker->message = outcome.error;
            }
            try {
                marker->write(settings.runDir);
            } catch (const PatrolError &e) {
                if (outcome.error.isEmpty())
                    outcome.error = e.message();
            }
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
