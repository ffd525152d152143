#include "RunController.h"

#include "CellTable.h"
#include "PatrolError.h"
#include "TrainingTask.h"
#include "learn/RunSummary.h"
#include "sweep/SweepFolder.h"
#include "sweep/SweepSpec.h"

#include <QDateTime>
#include <QDir>
#include <QFileInfo>

#include <optional>

namespace patrol::studio {

RunController::RunController(QObject *parent)
    : QObject(parent), m_task(new TrainingTask(this))
{
    connect(m_task, &TrainingTask::finished, this, [this](const TrainResult &result) { Q_EMIT runFinished(m_runDir, result.canceled); });
    connect(m_task, &TrainingTask::failed, this, &RunController::errorReported);
}

RunController::~RunController() = default;

void RunController::setCells(std::shared_ptr<const CellTable> cells, const QString &zoneName)
{
    m_cells = std::move(cells);
    m_zoneName = zoneName;
    Q_EMIT cellsChanged();
}

bool RunController::hasCells() const
{
    return m_cells && m_cells->size() > 0;
}

bool RunController::isTraining() const
{
    return m_task->isRunning();
}

QString RunController::liveRun() const
{
    return isTraining() ? m_runDir : QString();
}

bool RunController::start(TrainerSettings settings)
{
    if (!hasCells()) {
        Q_EMIT errorReported(tr("Train: build a grid first"));
        return false;
    }
    if (isTraining())
        return false;
    const QString base = m_runsFolder.isEmpty() ? QDir::currentPath() : m_runsFolder;
    const QString stamp = QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString dir = QDir(base).filePath(stamp);
    for (int k = 2; QFileInfo::exists(dir); ++k)
        dir = QDir(base).filePath(stamp + QStringLiteral("-%1").arg(k));
    settings.runDir = dir;
    settings.cellsPath = QDir(dir).filePath(QStringLiteral("cells.jsonl"));
    settings.resume = false;
    settings.folderLabel = QStringLiteral("run folder"); // the studio has no --out
    settings.zoneName = m_zoneName;
    try {
        if (!QDir().mkpath(dir))
            throw PatrolError(QStringLiteral("run folder %1: cannot be created").arg(dir));
        m_cells->writeJsonl(settings.cellsPath);
    } catch (const PatrolError &e) {
        Q_EMIT errorReported(e.message());
        return false;
    }
    m_runDir = dir;
    m_viewedRun.clear();
    m_task->start(settings);
    Q_EMIT runStarted(dir, 0, settings.learn.totalEnvSteps);
    return true;
}

QString RunController::newSweepFolder() const
{
    const QString base = m_runsFolder.isEmpty() ? QDir::currentPath() : m_runsFolder;
    const QString stamp = QStringLiteral("sweep-") + QDateTime::currentDateTime().toString(QStringLiteral("yyyyMMdd-HHmmss"));
    QString dir = QDir(base).filePath(stamp);
    for (int k = 2; QFileInfo::exists(dir); ++k)
        dir = QDir(base).filePath(stamp + QStringLiteral("-%1").arg(k));
    return dir;
}

bool RunController::planSweep(const TrainerSettings &settings, const QList<qint64> &seeds, const QString &sweepDir, int evaluateEpisodes,
                              quint64 evaluateSeed)
{
    if (!hasCells()) {
        Q_EMIT errorReported(tr("Plan Sweep: build a grid first"));
        return false;
    }
    const QDir dir(sweepDir);
    const bool isSweep = dir.exists(QStringLiteral("sweep.json"));
    if (!isSweep && dir.exists() && !dir.isEmpty(QDir::AllEntries | QDir::NoDotAndDotDot | QDir::Hidden)) {
        Q_EMIT errorReported(tr("Plan Sweep: %1 holds other files and no sweep.json; choose an empty or new folder").arg(QDir::toNativeSeparators(sweepDir)));
        return false;
    }
    try {
        if (!QDir().mkpath(sweepDir))
            throw PatrolError(QStringLiteral("sweep folder %1: cannot be created").arg(sweepDir));
        const QString cells = dir.absoluteFilePath(QStringLiteral("cells.jsonl"));
        m_cells->writeJsonl(cells);
        SweepFolder::plan(SweepSpec::fromTrainerSettings(settings, seeds, cells, evaluateEpisodes, evaluateSeed), dir.absolutePath());
    } catch (const PatrolError &e) {
        Q_EMIT errorReported(tr("Plan Sweep: %1").arg(e.message()));
        return false;
    }
    Q_EMIT sweepPlanned(dir.absolutePath());
    return true;
}

std::optional<RunSummary> RunController::readIdleRun(const QString &runDir, const QString &action)
{
    if (isTraining()) {
        Q_EMIT errorReported(tr("%1: a run is training; cancel it or wait for it to finish").arg(action));
        return std::nullopt;
    }
    try {
        return RunSummary::read(runDir);
    } catch (const PatrolError &e) {
        Q_EMIT errorReported(e.message());
        return std::nullopt;
    }
}

bool RunController::resume(const QString &runDir)
{
    const std::optional<RunSummary> read = readIdleRun(runDir, tr("Resume"));
    if (!read)
        return false;
    const RunSummary &run = *read;
    if (!run.isResumable()) {
        Q_EMIT errorReported(tr("Resume %1: only a canceled or interrupted run with a checkpoint can be resumed (this one is %2)")
                                 .arg(QDir::toNativeSeparators(run.runDir), runStatusName(run.status)));
        return false;
    }
    // The run's own cells and settings; the trainer takes the learn config from the checkpoint.
    TrainerSettings s;
    s.scenario = run.scenario;
    s.learn = run.learn;
    s.seed = run.seed;
    s.threads = run.threads;
    s.runDir = run.runDir;
    s.cellsPath = QDir(run.runDir).filePath(QStringLiteral("cells.jsonl"));
    s.resume = true;
    s.folderLabel = QStringLiteral("run folder");
    s.zoneName = run.zoneName;
    m_runDir = run.runDir;
    m_viewedRun.clear();
    Q_EMIT runResumed(run);
    m_task->start(s);
    Q_EMIT runStarted(run.runDir, run.envSteps, run.learn.totalEnvSteps);
    return true;
}

bool RunController::reopen(const QString &runDir)
{
    const std::optional<RunSummary> read = readIdleRun(runDir, tr("Reopen"));
    if (!read)
        return false;
    m_viewedRun = read->runDir;
    m_runDir = read->runDir;
    Q_EMIT runReopened(*read);
    return true;
}

void RunController::duplicate(const RunSummary &run)
{
    Q_EMIT settingsOffered(run);
}

void RunController::forget(const QString &runDir)
{
    if (!m_viewedRun.isEmpty() && m_viewedRun == QFileInfo(runDir).absoluteFilePath()) {
        m_viewedRun.clear();
        Q_EMIT viewedRunCleared();
    }
}

} // namespace patrol::studio
