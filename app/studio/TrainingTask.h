#pragma once

#include "learn/Trainer.h"

#include <QFutureWatcher>
#include <QJsonObject>
#include <QObject>
#include <QPointer>

#include <atomic>
#include <memory>

namespace patrol {
class Feedback;
}

namespace patrol::studio {

// Runs a patrol::Trainer on a worker thread (QtConcurrent), after QGIS's QgsTask: the trainer's
// records arrive here as queued signals on the GUI thread, and start/pause/resume/cancel go through
// a patrol::Feedback. Cancel takes effect at the next iteration boundary or evaluation step of the
// trainer, which writes a checkpoint of the last complete iteration first.
// The run folder's status.json (learn/RunSummary.h) says running while it trains, then finished,
// canceled (Cancel), interrupted (the task was destroyed mid-run: the studio closed) or failed.
// A resumed run (settings.resume) first re-emits the records the folder holds up to its checkpoint.
class TrainingTask : public QObject
{
    Q_OBJECT
public:
    explicit TrainingTask(QObject *parent = nullptr);
    ~TrainingTask() override;

    bool isRunning() const { return m_running; }
    bool isPaused() const;
    const TrainerSettings &settings() const { return m_settings; }

public Q_SLOTS:
    // Starts training (a running one must have finished); errors in the settings (an unreadable
    // cells file, a checkpoint of another scenario) arrive through failed().
    void start(const patrol::TrainerSettings &settings);
    void pause();
    void resume();
    void cancel();

Q_SIGNALS:
    void started();
    void recordReceived(const QJsonObject &record);
    void progressChanged(double percent);
    void finished(const patrol::TrainResult &result);
    void failed(const QString &message);

private:
    struct Outcome
    {
        TrainResult result;
        QString error;
    };
    TrainerSettings m_settings;
    QPointer<Feedback> m_feedback;
    QFutureWatcher<Outcome> m_watcher;
    bool m_running = false;
    std::shared_ptr<std::atomic<bool>> m_shuttingDown = std::make_shared<std::atomic<bool>>(false);
};

} // namespace patrol::studio

Q_DECLARE_METATYPE(patrol::TrainResult)
