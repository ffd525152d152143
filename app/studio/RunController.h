#pragma once

#include "learn/Trainer.h"

#include <QObject>
#include <QString>

#include <memory>
#include <optional>

namespace patrol {
class CellTable;
struct RunSummary;
}

namespace patrol::studio {

class TrainingTask;

// The project's training activity, without widgets: the one TrainingTask, the grid it trains on,
// the folder new runs go to, the run training now and the run whose curves are shown. The Training
// dock starts runs here and shows what it announces; the Runs dock reopens, resumes and duplicates
// runs here; neither knows the other.
class RunController : public QObject
{
    Q_OBJECT
public:
    explicit RunController(QObject *parent = nullptr);
    ~RunController() override;

    // The cell table to train on (the built grid) and the name of the zone it was built for,
    // recorded in each new run's config.json; null: nothing can start.
    void setCells(std::shared_ptr<const CellTable> cells, const QString &zoneName = {});
    bool hasCells() const;
    // Where new runs go: a folder per run, named by its start time, under `folder` (the current
    // folder when empty).
    void setRunsFolder(const QString &folder) { m_runsFolder = folder; }
    const QString &runsFolder() const { return m_runsFolder; }

    TrainingTask *task() const { return m_task; }
    bool isTraining() const;
    // The run training now, or the last one started or reopened.
    QString currentRunDir() const { return m_runDir; }
    // The run training now; empty when none is.
    QString liveRun() const;
    // The run whose curves are shown after reopen (empty while training or before).
    QString viewedRun() const { return m_viewedRun; }

    // Writes cells.jsonl into a new run folder and starts training with `settings` (its run folder
    // and cells path are set here); false (and errorReported) if there is no grid, a run is
    // training or the folder cannot be written.
    bool start(TrainerSettings settings);
    // Continues a canceled or interrupted run in its own folder from checkpoint.pt, with its own
    // cells and settings (runResumed, then runStarted).
    bool resume(const QString &runDir);
    // Shows a finished run, read-only (runReopened).
    bool reopen(const QString &runDir);
    // Offers a run's settings for a new run (settingsOffered).
    void duplicate(const RunSummary &run);
    // Plans a sweep that trains `settings` once per seed (SweepSpec::fromTrainerSettings) into
    // `sweepDir`, with the grid's cells written there as cells.jsonl, and announces it
    // (sweepPlanned). Planning over an existing sweep keeps its done runs whose configuration is
    // unchanged. False (and errorReported) without a grid, for a folder holding other files, bad
    // seeds or a folder that cannot be written.
    bool planSweep(const TrainerSettings &settings, const QList<qint64> &seeds, const QString &sweepDir, int evaluateEpisodes,
                   quint64 evaluateSeed);
    // A fresh folder for a sweep under the runs folder: "sweep-<start time>".
    QString newSweepFolder() const;
    // A run folder was deleted: it is no longer shown (viewedRunCleared when it was).
    void forget(const QString &runDir);

Q_SIGNALS:
    void errorReported(const QString &message);
    void cellsChanged();
    // `stepsAtStart`: the env steps the run already had (a resumed run); `budget`: its total.
    void runStarted(const QString &runDir, long long stepsAtStart, long long budget);
    void runFinished(const QString &runDir, bool canceled);
    void runResumed(const patrol::RunSummary &run);
    void runReopened(const patrol::RunSummary &run);
    void settingsOffered(const patrol::RunSummary &run);
    void viewedRunCleared();
    void sweepPlanned(const QString &sweepDir);

private:
    // The run's summary, or nothing (and errorReported) when its files cannot be read or a run is
    // training (`action` names the refused action).
    std::optional<RunSummary> readIdleRun(const QString &runDir, const QString &action);

    std::shared_ptr<const CellTable> m_cells;
    QString m_zoneName;
    QString m_runsFolder;
    QString m_runDir;
    QString m_viewedRun;
    TrainingTask *m_task = nullptr;
};

} // namespace patrol::studio
