#pragma once

#include "StudioTask.h"
#include "learn/Trainer.h"

#include <QJsonObject>

#include <atomic>
#include <memory>

namespace patrol::studio {

// Runs a patrol::Trainer on a worker thread (StudioTask): the trainer's records arrive here as
// queued signals on the GUI thread, and pause/resume/cancel go through the job's Feedback. Cancel
// takes effect at the next iteration boundary or evaluation step of the trainer, which writes a
// checkpoint of the last complete iteration first; the result (canceled = true) then arrives
// through finished().
// The run folder's status.json (RunFolder) says running while it trains, then finished,
// canceled (Cancel), interrupted (the task was destroyed mid-run: the studio closed) or failed.
// A resumed run (settings.resume) first re-emits the records the folder holds up to its checkpoint.
class TrainingTask : public StudioTask<TrainResult>
{
    Q_OBJECT
public:
    explicit TrainingTask(QObject *parent = nullptr);
    ~TrainingTask() override;

    bool isPaused() const;
    const TrainerSettings &settings() const { return m_settings; }

public Q_SLOTS:
    // Starts training (a running one must have finished); errors in the settings (an unreadable
    // cells file, a checkpoint of another scenario) arrive through failed().
    void start(const patrol::TrainerSettings &settings);

Q_SIGNALS:
    void recordReceived(const QJsonObject &record);
    void finished(const patrol::TrainResult &result);

private:
    TrainerSettings m_settings;
    std::shared_ptr<std::atomic<bool>> m_shuttingDown = std::make_shared<std::atomic<bool>>(false);
};

} // namespace patrol::studio

Q_DECLARE_METATYPE(patrol::TrainResult)
