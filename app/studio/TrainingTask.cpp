#include "TrainingTask.h"

#include "Feedback.h"
#include "PatrolError.h"
#include "learn/RunFolder.h"

#include <QPointer>

#include <optional>

namespace patrol::studio {

TrainingTask::TrainingTask(QObject *parent)
    : StudioTask(parent)
{
    qRegisterMetaType<patrol::TrainResult>();
    setCancelYieldsResult(true);
}

TrainingTask::~TrainingTask()
{
    // A run stopped this way (the studio closes) is "interrupted", not "canceled": resumable.
    *m_shuttingDown = true;
    cancelAndWait();
}

bool TrainingTask::isPaused() const
{
    return feedback() && feedback()->isPaused();
}

void TrainingTask::start(const TrainerSettings &settings)
{
    if (isRunning())
        return;
    m_settings = settings;
    QPointer<TrainingTask> self(this);
    const std::shared_ptr<std::atomic<bool>> shuttingDown = m_shuttingDown;
    startJob([settings, self, shuttingDown](Feedback *feedback) {
        // From the worker thread: queue it to the GUI thread.
        const auto post = [self](const QJsonObject &record) {
            if (self)
                QMetaObject::invokeMethod(self.data(), [self, record] {
                    if (self)
                        Q_EMIT self->recordReceived(record);
                }, Qt::QueuedConnection);
        };
        const RunFolder folder(settings.runDir);
        std::optional<RunStatusMarker> marker;
        TrainResult result;
        std::shared_ptr<RunFolderLock> lock; // the run folder stays ours until status.json is final
        try {
            tuneForTraining(settings.threads);
            Trainer trainer(settings);
            lock = trainer.runLock();
            // A resumed run: what it has behind it (the trainer kept the records up to its
            // checkpoint), ahead of the new records, so the curves continue.
            if (settings.resume)
                for (const QJsonObject &record : folder.curveRecords())
                    post(record);
            trainer.setRecordCallback(post);
            // status.json: running, from which iteration (see RunSummary).
            marker = folder.beginSession(trainer.iteration());
            result = trainer.run(feedback);
        } catch (const std::exception &e) {
            // A trainer that could not start (bad settings, a checkpoint of another scenario)
            // leaves the run's status as it was.
            if (marker) {
                const auto *patrolError = dynamic_cast<const PatrolError *>(&e);
                try {
                    folder.endSession(*marker, RunStatus::Failed, patrolError ? patrolError->message() : QString::fromUtf8(e.what()));
                } catch (const PatrolError &) {
                    // The training error is the one to report.
                }
            }
            throw;
        }
        folder.endSession(*marker, !result.canceled ? RunStatus::Finished : *shuttingDown ? RunStatus::Interrupted : RunStatus::Canceled);
        return result;
    }, [this](TrainResult result) { Q_EMIT finished(result); });
}

} // namespace patrol::studio
